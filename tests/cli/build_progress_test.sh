#!/usr/bin/env bash
# scripts/build.sh in a log (not a terminal) is never silent for more than ~12 s, also when
# ninja finishes steps often but crosses no 10 % mark for a long time (seen on a cold build:
# 43 s without a line). A fake ninja finishes one step of 1000 a second for 24 s.
#   build_progress_test.sh SOURCE_DIR
set -uo pipefail
src=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/root/scripts" "$work/root/build" "$work/bin"
cp "$src/scripts/build.sh" "$work/root/scripts/"
printf '#!/bin/sh\nexit 0\n' > "$work/root/scripts/install-deps.sh"  # the packages are not what is tested
: > "$work/root/build/build.ninja"                                      # configured already
cat > "$work/bin/ninja" <<'NINJA'
#!/bin/sh
i=1
while [ $i -le 24 ]; do echo "[$i/1000] Building CXX object x$i.o"; sleep 1; i=$((i + 1)); done
NINJA
chmod +x "$work/bin/ninja"
PATH="$work/bin:$PATH" bash "$work/root/scripts/build.sh" default derivcheck 2>&1 </dev/null \
  | while IFS= read -r l; do echo "$SECONDS $l"; done > "$work/log"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
cat "$work/log"
said=$(grep -c 'derivcheck: building derivcheck: [0-9]*/1000' "$work/log")
[ "$said" -ge 2 ] || fail "expected at least two progress lines in 24 s, got $said"
grep -q 'built derivcheck in' "$work/log" || fail "no closing line"
prev=$(head -1 "$work/log" | cut -d' ' -f1)
while read -r t _; do
  [ $(( t - prev )) -le 12 ] || fail "silent for $(( t - prev )) s"
  prev=$t
done < "$work/log"
echo "$failures failures"
[ "$failures" -eq 0 ]
