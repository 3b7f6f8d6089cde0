#!/usr/bin/env bash
# `derivcheck expand` end to end: the printed block equals the golden file (and so is what the
# unit test checked), -o writes it atomically, --emit latex prints the fragment, and the exit
# codes: 0 every step proved, 2 usage, 65 bad input (bad expression, file with errors).
#   cli_test.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
derivcheck=$1
cd "$2" || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
expect() {  # expect CODE ARGS...
  local want=$1; shift
  "$derivcheck" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  [ "$got" = "$want" ] || fail "derivcheck $* exited $got, expected $want: $(cat "$tmp/err")"
}

expect 0 expand derivations/rotation_unit.deriv --expr 'q*pure(p)*conj(q)' --target 'matrix-of p'
diff -u tests/golden/expand/qpq.deriv "$tmp/out" >&2 || fail "stdout differs from tests/golden/expand/qpq.deriv"
grep -q "accepted the generated derivation 'expansion': 6 of 6 steps proved" "$tmp/err" || fail "no verdict on stderr: $(cat "$tmp/err")"
expect 0 expand derivations/rotation_unit.deriv --expr 'q*pure(p)*conj(q)' --target 'matrix-of p' --emit latex
diff -u tests/golden/expand/qpq.tex "$tmp/out" >&2 || fail "--emit latex differs from tests/golden/expand/qpq.tex"
expect 0 expand derivations/reflections.deriv --expr 'pure(n)*pure(p)*pure(n)' -o "$tmp/r.deriv"
diff -u tests/golden/expand/reflection.deriv "$tmp/r.deriv" >&2 || fail "-o differs from tests/golden/expand/reflection.deriv"
[ ! -s "$tmp/out" ] || fail "-o also printed to stdout"
# the written block, pasted after the file, passes derivcheck check
cat derivations/reflections.deriv "$tmp/r.deriv" >"$tmp/pasted.deriv"
expect 0 check --quiet "$tmp/pasted.deriv"

expect 65 expand derivations/rotation_unit.deriv --expr 'q*pure(p'
expect 65 expand derivations/rotation_unit.deriv --expr 'q*g'
printf 'vector x\nvector x\n' >"$tmp/bad.deriv"
expect 65 expand "$tmp/bad.deriv" --expr 'pure(x)*pure(x)'
expect 65 expand "$tmp/missing.deriv" --expr 'pure(x)*pure(x)'
expect 65 expand derivations/rotation_unit.deriv --expr 'q*pure(p)*conj(q)' --name qpq   # the name is taken
expect 2 expand derivations/rotation_unit.deriv --expr 'q*q' --target 'towards p'
expect 2 expand derivations/rotation_unit.deriv --expr 'q*q' --emit pdf

# the LaTeX compiles (as tests/latex/compile.sh compiles the latex golden files)
if command -v pdflatex >/dev/null; then
  for f in qpq reflection two_reflections; do
    printf '\\documentclass{article}\\usepackage{amsmath,amssymb,booktabs}\\usepackage[margin=1cm,landscape]{geometry}\n\\begin{document}\n\\input{%s}\n\\end{document}\n' \
      "$PWD/tests/golden/expand/$f.tex" >"$tmp/$f-doc.tex"
    (cd "$tmp" && pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error "$f-doc.tex" >/dev/null 2>&1) ||
      fail "tests/golden/expand/$f.tex does not compile"
  done
else
  fail "pdflatex not found; run scripts/install-deps.sh"
fi

[ "$fails" = 0 ] && echo "expand cli: all passed"
exit "$fails"
