#!/usr/bin/env bash
# The first ten minutes, end to end: clone the repository into a temporary directory and run the
# README's first command there, with a fresh build directory, as a new user would:
#   scripts/derivcheck check derivations/
# It must configure and build (the derivcheck binary only), say so while it does (progress lines,
# never silent for more than 15 s), and print verdicts with file:line:col. Uses the shared ccache,
# so that in CI it costs a link and cache hits rather than a cold build (label slow).
#   quickstart_test.sh SOURCE_DIR SCRATCH_DIR
# The clone goes below SCRATCH_DIR (the build tree) rather than /tmp, and CCACHE_BASEDIR is the
# longest directory both paths share: ccache then sees the clone's compilations, whose command
# lines name the clone's paths, with paths relative to the build directory, as in the source
# tree's own build, and finds its objects.
set -uo pipefail
source_dir=$(realpath "$1")
mkdir -p "$2"
work=$(mktemp -d "$(realpath "$2")/quickstart.XXXXXX")
trap 'rm -rf "$work"' EXIT
common=$source_dir
while [[ $work != "$common"/* ]]; do common=$(dirname "$common"); done
[ "$common" = / ] || export CCACHE_BASEDIR="$common"
fail() { echo "FAIL: $*" >&2; exit 1; }

git clone -q --no-hardlinks "$source_dir" "$work/derivcheck" || fail "git clone $source_dir"
# the working tree's uncommitted changes too: the test is of what is being developed
git -C "$source_dir" diff HEAD --binary | git -C "$work/derivcheck" apply --allow-empty - 2>/dev/null \
  || fail "could not apply the working tree's changes to the clone"
git -C "$source_dir" ls-files --others --exclude-standard -z \
  | (cd "$source_dir" && xargs -0 -r cp --parents -t "$work/derivcheck") || fail "could not copy new files"
cd "$work/derivcheck" || exit 1
[ ! -e build ] || fail "the clone has a build directory"

# stderr is not a terminal here (a CI log): each line it prints is timestamped as it arrives
start=$(date +%s)
scripts/derivcheck check derivations/ >"$work/out.txt" \
  2> >(while IFS= read -r line; do printf '%s %s\n' "$(date +%s)" "$line"; done >"$work/err.txt")
code=$?
end=$(date +%s)
sleep 1  # let the timestamping loop finish
echo "quick start: exit $code after $(( end - start )) s; stderr:"
cat "$work/err.txt"

[ "$code" -eq 0 ] || { cat "$work/out.txt"; fail "scripts/derivcheck check derivations/ exited $code"; }
grep -qE '^summary: [0-9]+ files, ' "$work/out.txt" || fail "no summary line"
grep -qE '^ +. (step [0-9]+, )?derivations/[a-z_]+\.deriv:[0-9]+:[0-9]+: proved' "$work/out.txt" \
  || { head -20 "$work/out.txt"; fail "no verdict line with file:line:col"; }
grep -q 'derivcheck: configuring' "$work/err.txt" || fail "no 'configuring' line"
grep -qE 'derivcheck: building derivcheck: [0-9]+/[0-9]+ ' "$work/err.txt" || fail "no progress line (building derivcheck: N/M)"
grep -q 'derivcheck: built derivcheck in' "$work/err.txt" || fail "no 'built' line"
# only the binary was built: no test or benchmark executables
[ -x build/src/cli/derivcheck ] || fail "no build/src/cli/derivcheck"
[ ! -e build/tests/unit/test_core ] || fail "the quick start built the unit tests"
[ ! -e build/bench/bench_derivcheck ] || fail "the quick start built the benchmarks"

# never silent for more than 15 s, from the start to the first line and between lines
prev=$start gap=0
while read -r t _; do
  [ $(( t - prev )) -gt "$gap" ] && gap=$(( t - prev ))
  prev=$t
done <"$work/err.txt"
[ $(( end - prev )) -gt "$gap" ] && gap=$(( end - prev ))
echo "longest silence: $gap s"
[ "$gap" -le 15 ] || fail "silent for $gap s (more than 15 s)"

# a second call is fast and says nothing about building
second_start=$(date +%s%N)
scripts/derivcheck --version >/dev/null 2>"$work/err2.txt" || fail "second call failed"
ms=$(( ($(date +%s%N) - second_start) / 1000000 ))
echo "second call: $ms ms"
[ ! -s "$work/err2.txt" ] || { cat "$work/err2.txt"; fail "the second call printed to stderr"; }
echo "PASS"
