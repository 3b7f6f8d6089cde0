#!/usr/bin/env bash
# Compiles every golden .tex with a real pdflatex, as a course's CI would: the standalone
# documents as they are, and the fragments the way slides use them, \input one per page of the
# size of a Beamer frame (align* fragments as they are; aligned fragments, made here, inside
# \[ \]). Beamer itself needs pgf (Debian's texlive-pictures), which the test set-up does not
# install; the fragments use nothing a frame does not have.
# Fails when pdflatex is missing (scripts/install-deps.sh installs it), when a document does
# not compile, or when a character had no glyph.
#   compile.sh GOLDEN_DIR DERIVCHECK
set -euo pipefail
golden=$(cd "$1" && pwd)
derivcheck=$2
command -v pdflatex >/dev/null || { echo "compile.sh: pdflatex not found; run scripts/install-deps.sh" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

compile() {  # compile.sh's one way to run pdflatex: no shell escape, stop at the first error
  local doc=$1
  if ! (cd "$tmp" && pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error "$doc" >"$doc.out" 2>&1); then
    echo "FAIL: $doc does not compile:" >&2
    grep -A8 '^!' "$tmp/${doc%.tex}.log" >&2 || tail -40 "$tmp/$doc.out" >&2
    exit 1
  fi
  if grep -q 'Missing character' "$tmp/${doc%.tex}.log"; then
    echo "FAIL: $doc uses a character its fonts do not have:" >&2
    grep 'Missing character' "$tmp/${doc%.tex}.log" >&2
    exit 1
  fi
  [ -s "$tmp/${doc%.tex}.pdf" ] || { echo "FAIL: $doc made no PDF" >&2; exit 1; }
  echo "ok: $doc ($(grep -c . "$tmp/$doc" || true) lines)"
}

# 1. the standalone documents
n=0
for f in "$golden"/*.tex; do
  cp "$f" "$tmp/"
  compile "$(basename "$f")"
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "FAIL: no golden .tex in $golden" >&2; exit 1; }

# 2. the golden fragments on slide-sized pages, and aligned fragments made now inside \[ \]
mkdir -p "$tmp/fragments" "$tmp/aligned"
cp "$golden"/fragments/*.tex "$tmp/fragments/"
(cd "$golden" && "$derivcheck" latex rotation.deriv marks.deriv --env aligned -o "$tmp/aligned" >/dev/null) || {
  code=$?
  [ "$code" -eq 1 ] || { echo "FAIL: derivcheck latex --env aligned exited $code" >&2; exit 1; }
}
{
  echo '\documentclass[10pt]{article}'
  echo '\usepackage[paperwidth=128mm,paperheight=96mm,margin=4mm]{geometry}'
  echo '\usepackage{amsmath,amssymb,booktabs}'
  echo '\begin{document}'
  for f in "$tmp"/fragments/*.tex; do
    echo "\\input{fragments/$(basename "$f" .tex)}\\newpage"
  done
  for f in "$tmp"/aligned/*.tex; do
    if head -1 "$f" | grep -q '^% table '; then
      echo "\\input{aligned/$(basename "$f" .tex)}\\newpage"
    else
      echo "\\[\\input{aligned/$(basename "$f" .tex)}\\]\\newpage"
    fi
  done
  echo '\end{document}'
} >"$tmp/slides.tex"
compile slides.tex
echo "compiled $((n + 1)) documents"
