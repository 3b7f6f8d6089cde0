#!/usr/bin/env bash
# Every C++ file in src/, tests/ and bench/ is formatted as .clang-format says. Formatting differs
# between clang-format versions, so the test runs only with the version the style was fixed with
# (14, Debian bookworm's) and is skipped otherwise (exit 77), as it is without clang-format.
# To fix a failure: scripts/format.
# usage: format_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
version=$(clang-format --version 2>/dev/null || true)
if ! grep -q 'clang-format version 14\.' <<< "$version"; then
  echo "clang-format 14 not found (${version:-none}): skipped"
  exit 77
fi
mapfile -t files < <(git ls-files -- 'src/*.cpp' 'src/*.h' 'tests/*.cpp' 'tests/*.h' 'bench/*.cpp' 'bench/*.h' \
                       ':!tests/structure/fixtures' 2>/dev/null ||
                     find src tests bench -path '*/fixtures' -prune -o \( -name '*.cpp' -o -name '*.h' \) -print)
unformatted=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  if ! clang-format --dry-run --Werror "$f" > /dev/null 2>&1; then unformatted+=("$f"); fi
done
if [ "${#unformatted[@]}" -gt 0 ]; then
  printf '%s: error: not formatted as .clang-format says (run scripts/format)\n' "${unformatted[@]}"
  exit 1
fi
echo "${#files[@]} files formatted as .clang-format says"
