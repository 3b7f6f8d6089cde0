#!/usr/bin/env bash
# What a new user runs into first: a .tex or .md file given to `check` (one E503 error, not a
# wall of E001), a file that cannot be read (E501 says why), `expand`, which does not repeat
# the file's own warnings on every run unless --verbose, and a bad option value.
#   first_contact_test.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
derivcheck=$(realpath "$1") src=$(realpath "$2")
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$tmp" || exit 2

# .tex and .md: one error each, E503, saying what the file is and what reads .deriv files
printf '\\documentclass{article}\n\\begin{document}\n$x^2$\n\\end{document}\n' > slides.tex
printf '# Notes\n\n* $q p \\bar q$\n' > notes.md
out=$("$derivcheck" check --color=never slides.tex notes.md 2>&1); code=$?
[ "$code" -eq 65 ] || fail ".tex/.md: exit $code, expected 65"
[ "$(grep -c 'error:' <<<"$out")" -eq 2 ] || fail ".tex/.md: expected exactly two errors, got:
$out"
grep -q '^slides.tex: error: not a derivation file: this is a LaTeX file; derivcheck check reads .deriv files.* \[E503\]$' <<<"$out" \
  || fail ".tex: no E503 line: $out"
grep -q '^notes.md: error: not a derivation file: this is a Markdown file.* \[E503\]$' <<<"$out" || fail ".md: no E503 line: $out"
grep -q 'E001\|E104' <<<"$out" && fail ".tex/.md were parsed: $out"
# in the JSON report too, as a file with errors
"$derivcheck" check slides.tex --report json=report.json >/dev/null 2>&1
grep -q '"E503"' report.json || fail "JSON report has no E503"

# E501 says why
out=$("$derivcheck" check --color=never missing.deriv 2>&1); code=$?
[ "$code" -eq 65 ] || fail "missing file: exit $code"
grep -q '^missing.deriv: error: cannot read file: No such file or directory \[E501\]$' <<<"$out" || fail "missing file: $out"
printf 'real x\nclaim c:\n  x = x\nend\n\xff\n' > latin1.deriv
out=$("$derivcheck" check --color=never latin1.deriv 2>&1)
grep -q 'cannot read file: not UTF-8 (line 5, column 1) \[E501\]' <<<"$out" || fail "not UTF-8: $out"

# expand: the file's own warnings only with --verbose
cp "$src/derivations/rotation_unit.deriv" with_warning.deriv
printf '\nreal a\nclaim uncited "Uses one without citing it":\n  assume one: a^2 = 1\n  a^4 = 1\nend\n' >> with_warning.deriv
# Captured first: with pipefail, `derivcheck | grep -q` fails when grep exits early and the
# writer gets SIGPIPE (seen in CI).
out=$("$derivcheck" check with_warning.deriv 2>&1)
grep -q 'W401' <<<"$out" || fail "the fixture has no W401 warning: $out"
args=(expand with_warning.deriv --expr 'q*pure(p)*conj(q)' --target 'matrix-of p')
"$derivcheck" "${args[@]}" >/dev/null 2>err.txt; code=$?
[ "$code" -eq 0 ] || fail "expand: exit $code: $(cat err.txt)"
grep -q 'W401' err.txt && fail "expand printed the file's warning without --verbose: $(cat err.txt)"
grep -q '1 warning about the file itself not shown' err.txt || fail "expand does not say a warning was left out: $(cat err.txt)"
"$derivcheck" "${args[@]}" --verbose >/dev/null 2>err.txt
grep -q 'W401' err.txt || fail "expand --verbose does not print the file's warning: $(cat err.txt)"

# a bad option value says what is wanted (CLI11's own check printed the range it tests, with the
# largest double written out in 309 digits)
printf 'real x\nclaim c:\n  x = x\nend\n' > ok.deriv
for bad in "check ok.deriv --step-timeout 0" "check ok.deriv --step-memory -1" \
           "check ok.deriv --max-input-bytes 0" "spot ok.deriv --points 0"; do
  # shellcheck disable=SC2086
  run $bad
  expect_rc 2 "$bad"
  expect_in "must be greater than 0, not" "$err" "$bad"
  [ "${#err}" -lt 200 ] || fail "$bad: a long message: $err"
done
run spot ok.deriv --tolerance -1
expect_in "--tolerance: must be 0 or more, not -1" "$err" "spot --tolerance -1"

finish "first contact"
