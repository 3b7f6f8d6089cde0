#!/usr/bin/env bash
# Golden tests of what `derivcheck latex` typesets and how it lays it out (author's
# parentheses, line breaks, Beamer, math titles, block selection): for every CASE.deriv in
# GOLDEN_DIR, `derivcheck latex CASE.deriv --standalone [CASE.args]` must write CASE.tex byte for
# byte, and CASE.tex must compile with pdflatex. DERIVCHECK_UPDATE_GOLDEN=1 rewrites CASE.tex.
#   layout_golden.sh DERIVCHECK GOLDEN_DIR
set -uo pipefail
derivcheck=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
golden=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
cd "$golden"
for deriv in *.deriv; do
  name=${deriv%.deriv}
  args=()
  [ -f "$name.args" ] && read -r -a args <"$name.args"
  code=0
  "$derivcheck" latex "$deriv" --standalone "${args[@]}" -o "$tmp/$name.tex" >"$tmp/$name.out" 2>&1 || code=$?
  [ "$code" -le 1 ] || { fail "$name: exit $code: $(cat "$tmp/$name.out")"; continue; }
  if [ "${DERIVCHECK_UPDATE_GOLDEN:-}" = 1 ]; then
    cp "$tmp/$name.tex" "$name.tex"
  elif ! diff -u "$name.tex" "$tmp/$name.tex" >"$tmp/diff"; then
    cat "$tmp/diff" >&2
    fail "$name.tex differs; review, then run scripts/update-golden latex"
  fi
  (cd "$tmp" && pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error "$name.tex" >"$name.pdflatex" 2>&1) ||
    { grep -A6 '^!' "$tmp/$name.log" >&2; fail "$name.tex does not compile"; }
done
[ "$fails" -eq 0 ] || exit 1
echo "ok: $(ls *.deriv | wc -l) layout cases"
