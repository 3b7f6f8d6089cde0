#!/usr/bin/env bash
# Golden test of derivcheck's console output: runs
#   BINARY check --color=never NAME.deriv [contents of NAME.args]
# in CASE_DIR and compares stdout, stderr and the exit code with NAME.expected.
# With DERIVCHECK_UPDATE_GOLDEN=1 it rewrites NAME.expected instead (review with git diff).
set -uo pipefail
binary=$1 dir=$2 name=$3
cd "$dir" || exit 2
args=()
[ -f "$name.args" ] && read -r -a args < "$name.args"
actual=$("$binary" check --color=never "$name.deriv" "${args[@]}" 2>&1; echo "[exit $?]")
if [ "${DERIVCHECK_UPDATE_GOLDEN:-0}" = 1 ]; then
  printf '%s\n' "$actual" > "$name.expected"
  echo "updated $dir/$name.expected"
  exit 0
fi
if [ ! -f "$name.expected" ]; then
  echo "missing $dir/$name.expected; create it with scripts/update-golden" >&2
  exit 1
fi
if ! diff -u "$name.expected" <(printf '%s\n' "$actual"); then
  echo "golden output differs for $dir/$name.deriv; if the change is intended: scripts/update-golden" >&2
  exit 1
fi
