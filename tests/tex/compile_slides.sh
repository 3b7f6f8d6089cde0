#!/usr/bin/env bash
# The example slides are real Beamer documents: each compiles with pdflatex -no-shell-escape,
# and so does the copy derivcheck tex --annotate writes of it.
#   compile_slides.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
bin=$(realpath "$1") src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
mkdir -p "$work/annotated"
for f in "$src"/examples/slides/*.tex; do
  "$bin" tex "$f" --annotate "$work/annotated/$(basename "$f")" >/dev/null 2>&1
done
for f in "$src"/examples/slides/*.tex "$work"/annotated/*.tex; do
  name=$(basename "$(dirname "$f")")-$(basename "$f" .tex)
  if ! (cd "$work" && timeout 120 pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error -jobname "$name" "$f" >"$name.stdout" 2>&1); then
    echo "FAIL: $name does not compile:"; grep -A5 '^!' "$work/$name.log" | head -20
    failures=$((failures + 1))
  fi
done
expected=$(( 2 * $(ls "$src"/examples/slides/*.tex | wc -l) ))
[ "$(ls "$work"/*.pdf 2>/dev/null | wc -l)" -eq "$expected" ] || { echo "FAIL: expected $expected PDFs"; failures=$((failures + 1)); }
echo "$failures failures"
[ "$failures" -eq 0 ]
