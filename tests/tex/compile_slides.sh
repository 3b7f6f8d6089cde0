#!/usr/bin/env bash
# The example slides are real Beamer documents: each compiles with pdflatex -no-shell-escape.
#   compile_slides.sh SOURCE_DIR
set -uo pipefail
src=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
for f in "$src"/examples/slides/*.tex; do
  name=$(basename "$f" .tex)
  if ! (cd "$work" && timeout 120 pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error "$f" >"$name.log.txt" 2>&1); then
    echo "FAIL: $name does not compile:"; grep -A5 '^!' "$work/$name.log" | head -20
    failures=$((failures + 1))
  fi
done
echo "$failures failures"
[ "$failures" -eq 0 ]
