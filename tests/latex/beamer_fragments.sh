#!/usr/bin/env bash
# The documented route for slides: fragments (`derivcheck latex DIR --beamer -o tex/`), each
# \input into a frame of the lecturer's own Beamer document, compile with
# pdflatex -no-shell-escape on a machine set up by scripts/install-deps.sh (Beamer needs pgf),
# one page per frame and no overfull box.
#   beamer_fragments.sh DERIVCHECK DERIVATIONS_DIR
set -euo pipefail
derivcheck=$1
corpus=$2
tmp=$(mktemp -d)
trap "rm -rf \"$tmp\"" EXIT
code=0
"$derivcheck" latex "$corpus" --beamer --exclude-expected-refuted -o "$tmp/tex" >"$tmp/derivcheck.out" 2>&1 || code=$?
[ "$code" -le 1 ] || { cat "$tmp/derivcheck.out" >&2; echo "FAIL: derivcheck latex exited $code" >&2; exit 1; }
{
  printf '%s\n' '\documentclass[11pt]{beamer}' '\usefonttheme[onlymath]{serif}' '\usepackage{booktabs}' '\begin{document}'
  for f in "$tmp"/tex/*.tex; do
    name=$(basename "$f" .tex)
    printf '\\begin{frame}{%s}\n  \\input{tex/%s}\n\\end{frame}\n' "${name//_/\\_}" "$name"
  done
  printf '%s\n' '\end{document}'
} >"$tmp/slides.tex"
frames=$(ls "$tmp"/tex/*.tex | wc -l)
(cd "$tmp" && pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error slides.tex >pdflatex.stdout 2>&1) || {
  grep -A8 '^!' "$tmp/slides.log" >&2 || tail -40 "$tmp/pdflatex.stdout" >&2
  exit 1
}
pages=$(pdfinfo "$tmp/slides.pdf" | awk '/^Pages/ {print $2}')
[ "$pages" = "$frames" ] || { echo "FAIL: $frames fragments gave $pages pages" >&2; exit 1; }
if grep -q '^Overfull \\hbox' "$tmp/slides.log"; then
  echo "FAIL: overfull boxes:" >&2
  grep -A2 '^Overfull \\hbox' "$tmp/slides.log" >&2
  exit 1
fi
echo "ok: $frames fragments compiled into Beamer frames"
