#!/usr/bin/env bash
# The issue's "done when": derivcheck latex derivations/ --standalone -o slides.tex && pdflatex
# slides.tex gives a PDF. Exit 1 (a block not as expected) still writes the document, and is the
# corpus test's business; anything else fails here.
#   bundled_pdf.sh DERIVCHECK DERIVATIONS_DIR
set -euo pipefail
derivcheck=$1
corpus=$2
command -v pdflatex >/dev/null || { echo "bundled_pdf.sh: pdflatex not found; run scripts/install-deps.sh" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
code=0
"$derivcheck" latex "$corpus" --standalone -o "$tmp/slides.tex" || code=$?
[ "$code" -le 1 ] || { echo "FAIL: derivcheck latex exited $code" >&2; exit 1; }
(cd "$tmp" && pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error slides.tex >slides.out 2>&1) || {
  grep -A8 '^!' "$tmp/slides.log" >&2 || tail -40 "$tmp/slides.out" >&2
  exit 1
}
[ -s "$tmp/slides.pdf" ] || { echo "FAIL: no PDF" >&2; exit 1; }
echo "ok: $(grep -c 'subsection\*' "$tmp/slides.tex") blocks typeset into slides.pdf"
