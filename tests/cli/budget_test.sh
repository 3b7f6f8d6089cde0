#!/usr/bin/env bash
# Every step has a time and a memory budget: past it the step is `limit` (exit 3), with what
# ran out, and the steps after it are still checked. Usage: budget_test.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
bin=$1 dir=$2/tests/cli/budget
fail() { echo "FAIL: $*" >&2; exit 1; }

start=$(date +%s)
out=$("$bin" check --color=never --step-timeout 2 "$dir/slow_step.deriv" 2>&1); rc=$?
elapsed=$(( $(date +%s) - start ))
[ $rc -eq 3 ] || fail "time budget: exit $rc, expected 3"$'\n'"$out"
grep -q "ran past its time budget of 2 s" <<<"$out" || fail "time budget: no message"$'\n'"$out"
[ "$(grep -c ': proved' <<<"$out")" -eq 2 ] || fail "time budget: the other steps were not proved"$'\n'"$out"
[ $elapsed -lt 15 ] || fail "time budget: took $elapsed s"

out=$("$bin" check --color=never --step-memory 16 --step-timeout 60 "$dir/big_step.deriv" 2>&1); rc=$?
[ $rc -eq 3 ] || fail "memory budget: exit $rc, expected 3"$'\n'"$out"
grep -q "ran past its memory budget of 16 MiB" <<<"$out" || fail "memory budget: no message"$'\n'"$out"
[ "$(grep -c ': proved' <<<"$out")" -eq 2 ] || fail "memory budget: the other steps were not proved"$'\n'"$out"

# R(q1...q8) aborted the process after 3.5 minutes (SIGABRT): now a limit at the budget
out=$("$bin" check --color=never --step-timeout 2 "$dir/rotation_of_eight.deriv" 2>&1); rc=$?
[ $rc -eq 3 ] || fail "R(q1...q8): exit $rc, expected 3"$'\n'"$out"
grep -q "ran past its time budget" <<<"$out" || fail "R(q1...q8): no message"$'\n'"$out"

# a chain of 10,000 lets inlines into a term 10,000 deep: checked, not a stack overflow
lets=$(mktemp); trap 'rm -f "$lets"' EXIT
{ echo "real x"; echo "let a0 = x"; for i in $(seq 1 10000); do echo "let a$i = a$((i - 1)) + 1"; done
  printf 'claim c:\n  a10000 = x + 10000\nend\n'; } > "$lets"
out=$("$bin" check --color=never "$lets" 2>&1); rc=$?
[ $rc -eq 0 ] || fail "10,000 lets: exit $rc"$'\n'"$(tail -3 <<<"$out")"
echo "budget tests passed"
