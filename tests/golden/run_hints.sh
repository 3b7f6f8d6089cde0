#!/usr/bin/env bash
# The hints table (tests/golden/errors/hints.tsv): for each mistake, a file with it inside a
# claim is checked, and the output must be a bad-input error (exit 65) that contains the row's
# hint. Every failing row is listed, not only the first.
#   run_hints.sh BINARY TABLE
set -uo pipefail
binary=$1 table=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows=0 failed=0
while IFS=$'\t' read -r mistake hint; do
  [[ -z $mistake || $mistake == \#* ]] && continue
  rows=$((rows + 1))
  printf 'real x, y, t, theta\nvector p, n\nquaternion q\nclaim c:\n  %s\nend\n' "$mistake" > "$work/m.deriv"
  out=$("$binary" check --color=never "$work/m.deriv" 2>&1)
  code=$?
  if [ "$code" -ne 65 ] || [[ $out != *"$hint"* ]]; then
    failed=$((failed + 1))
    printf 'FAIL: %s\n  want (exit 65): %s\n  got (exit %s):\n%s\n\n' "$mistake" "$hint" "$code" "$(sed 's/^/    /' <<<"$out")"
  fi
done < "$table"
echo "$rows mistakes, $failed without their hint"
[ "$rows" -ge 30 ] || { echo "the table must have at least 30 rows"; exit 1; }
[ "$failed" -eq 0 ]
