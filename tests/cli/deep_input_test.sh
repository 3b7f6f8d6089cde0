#!/usr/bin/env bash
# Deep input through the whole binary (parser, type checker, core, twin, reports): up to the
# documented limits it is checked; past them it is refused with E103 at a location. Never a
# crash: exit 0/1/3/65 only, and never a signal (SIGSEGV from a stack overflow is 139).
#   deep_input_test.sh DERIVCHECK
set -uo pipefail
derivcheck=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
repeat() { local s=$1 n=$2 out=""; for ((i = 0; i < n; ++i)); do out+=$s; done; printf '%s' "$out"; }

# check NAME EXPECTED_EXIT MESSAGE DECLARATIONS LHS RHS: one claim LHS = RHS
check() {
  local name=$1 want=$2 message=$3 decl=$4 lhs=$5 rhs=$6
  printf '%s\nclaim c:\n  %s = %s\nend\n' "$decl" "$lhs" "$rhs" >"$tmp/$name.deriv"
  timeout 120 "$derivcheck" check --color=never "$tmp/$name.deriv" >"$tmp/out" 2>&1
  local rc=$?
  [ "$rc" = "$want" ] || fail "$name: exit $rc, expected $want: $(head -c 600 "$tmp/out")"
  [ -z "$message" ] || grep -qF -- "$message" "$tmp/out" || fail "$name: no '$message' in: $(head -c 600 "$tmp/out")"
}

too_deep="error: expression nested too deeply: more than 200 levels of parentheses, brackets and calls [E103]"
too_long="error: expression too long: more than 3000 operations in a row [E103]"
for n in 66 199 200; do
  check "parens$n" 0 "✓ claim c" "real a" "$(repeat '(' $n)a$(repeat ')' $n)" a
  check "calls$n" 0 "✓ claim c" "real a" "$(repeat 'sqrt(' $n)a^2$(repeat ')' $n)" "$(repeat 'sqrt(' $n)a^2$(repeat ')' $n)"
done
# 201: refused, pointing at the 201st '(' (column 3 + 200)
check parens201 65 "parens201.deriv:3:203: $too_deep" "real a" "$(repeat '(' 201)a$(repeat ')' 201)" a
check parens10000 65 "$too_deep" "real a" "$(repeat '(' 10000)a$(repeat ')' 10000)" a
# chains of postfix operators: 10,000 refused; 2,999 (the longest allowed) checked, not crashed
check transpose10000 65 "transpose10000.deriv:3:3: $too_long" "real a" "[[1,2,3],[4,5,6],[7,8,9]]$(repeat '^T' 10000)" "[[1,2,3],[4,5,6],[7,8,9]]"
# (a power of a power, a^2^3, is refused: powers chain between transposes, A^T^1^T^1...)
check power10000 65 "power10000.deriv:3:3: $too_long" "real a" "a$(repeat '^T^1' 5000)" a
check power9200 65 "$too_long" "real x" "x$(repeat '^T^1' 4600)" x
check signs10000 65 "$too_long" "real a" "$(repeat '-' 10000)a" a
check transpose2998 0 "✓ claim c" "real a
let A = [[a,2,3],[4,5,6],[7,8,9]]" "A$(repeat '^T' 2998)" A
check power2999 0 "✓ claim c" "real a
let A = [[a,2,3],[4,5,6],[7,8,9]]" "A$(repeat '^T^1' 1499)^T" A
check signs2998 0 "✓ claim c" "real a" "$(repeat '-' 2998)a" a

[ "$fails" = 0 ] || { echo "$fails failures" >&2; exit 1; }
echo "deep input: all cases passed"
