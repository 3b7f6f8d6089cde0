#!/usr/bin/env bash
# A file with an expand block is one program, checked once: DERIVCHECK_TRACE prints one
# 'evaluate' phase per step the checker evaluates, and there are exactly as many as the steps
# the report lists (the claim before the block, the steps expand wrote, the claim after it).
#   trace_test.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
derivcheck=$1
cd "$2" || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
DERIVCHECK_TRACE=1 "$derivcheck" check tests/golden/expand/block.deriv >"$tmp/out" 2>"$tmp/err"
code=$?
[ "$code" = 0 ] || { echo "FAIL: derivcheck check exited $code: $(cat "$tmp/out" "$tmp/err")" >&2; exit 1; }
evaluated=$(grep -c '^  evaluate ' "$tmp/err")
# every step's line ends in its verdict: "✓ step 2, FILE:16:3: proved" (a claim's one step without "step N,")
reported=$(grep -cE 'tests/golden/expand/block.deriv:[0-9]+:[0-9]+: (proved|refuted|unknown|limit|vacuous|error)' "$tmp/out")
if [ "$reported" != 8 ] || [ "$evaluated" != "$reported" ]; then
  echo "FAIL: $evaluated step evaluations for $reported reported steps (expected 8 and 8)" >&2
  cat "$tmp/out" >&2
  exit 1
fi
echo "expand trace: $evaluated evaluations for $reported steps"
