#!/usr/bin/env bash
# No Catch2 test name holds a ';': CTest runs each discovered test as `test_X "NAME"`, and its list
# separator cuts NAME at the ';', so Catch matches no test case, runs none and exits 0 — the test
# passes without running (13 did until issue 14's lang branch, one of them failing when run).
#   test_names_test.sh SOURCE_DIR
set -uo pipefail
root=$1
found=$(grep -rn --include='*.cpp' --exclude-dir=fixtures -E 'TEST_CASE\("[^"]*;' "$root/tests" || true)
if [ -n "$found" ]; then
  printf '%s\n' "$found"
  echo "test_names: a Catch2 test name holds ';' (CTest cuts the name there; write ',')" >&2
  exit 1
fi
echo "test_names: no test name holds ';'"
