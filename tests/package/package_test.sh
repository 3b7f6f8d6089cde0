#!/usr/bin/env bash
# The package test (CTest: package/course-repo, label `package`):
#   package_test.sh SOURCE_DIR BUILD_DIR VERSION CMAKE CTEST GENERATOR [-D... for the vendored build]
# 1. `cmake --install` BUILD_DIR into a temporary prefix; the installed binary says its version.
# 2. find_package: a copy of examples/course-repo, configured against the prefix, builds and
#    passes its CTest; then, with a file broken on purpose added (and a directory of known
#    failures registered with EXPECT fail), exactly the expected tests fail and the broken
#    test's failure names the step and its line.
# 3. add_subdirectory: the same course with derivcheck vendored from SOURCE_DIR; `ctest -N`
#    lists the course's tests only (derivcheck's own are not built), and the results are the same.
# Where the installed derivcheck has `check --report`, the step is looked for in the JUnit file
# (and in the console output). A derivcheck without it (older than this test) gets REPORT junit
# dropped from the copied CMakeLists.txt, and the step is looked for in the console output only.
# Everything happens in a temporary directory, removed on success and kept on failure.
set -euo pipefail

src=$1 build=$2 version=$3 cmake=$4 ctest=$5 generator=$6
shift 6
vendored_args=("$@")
here="$src/tests/package"
example="$src/examples/course-repo"

work=$(mktemp -d "${TMPDIR:-/tmp}/derivcheck-package.XXXXXX")
# DERIVCHECK_KEEP_PACKAGE_TEST=1 keeps the directory after a success too, to look inside.
trap 'status=$?; if [ $status -eq 0 ] && [ "${DERIVCHECK_KEEP_PACKAGE_TEST:-0}" != 1 ]; then rm -rf "$work";
      else echo "package test: its files are kept in $work" >&2; fi' EXIT

step() { echo "package test: $* [${SECONDS}s]"; }
fail() { echo "package test: FAIL: $*" >&2; exit 1; }
# Runs a command with its output in a log file; on failure prints the log and stops.
run() {
  local log=$1; shift
  if ! "$@" >"$log" 2>&1; then
    cat "$log" >&2
    fail "command failed: $*"
  fi
}
# The test names `ctest -N` lists in build dir $1, sorted, one a line.
listed_tests() { (cd "$1" && "$ctest" -N) | sed -n 's/^ *Test *#[0-9]*: //p' | sort; }

# --- 1. install ------------------------------------------------------------------------------
prefix="$work/prefix"
step "installing $build into $prefix"
run "$work/install.log" "$cmake" --install "$build" --prefix "$prefix"
derivcheck="$prefix/bin/derivcheck"
[ -x "$derivcheck" ] || fail "no $derivcheck after cmake --install"
[ -f "$prefix/lib/cmake/derivcheck/derivcheckConfig.cmake" ] || fail "no derivcheckConfig.cmake installed"
[ "$("$derivcheck" --version)" = "derivcheck $version" ] || fail "derivcheck --version says '$("$derivcheck" --version)', not 'derivcheck $version'"
help=$("$derivcheck" check --help)
grep -q "^Exit codes:" <<<"$help" || fail "derivcheck check --help lists no exit codes"
grep -q "^  3   the only blocks that did not are those with steps that hit a size or time limit" <<<"$help" ||
  fail "derivcheck check --help does not document exit code 3"
if grep -q -- "--report" <<<"$help"; then
  junit=1
  step "the installed derivcheck has --report: checking the JUnit files"
else
  junit=0
  step "the installed derivcheck has no --report yet: dropping REPORT junit, checking console output"
fi

# A copy of the example with its CMakeLists.txt's first command after project() replaced by
# $1 (the way derivcheck is brought in), as a newcomer would copy it into a new repository.
make_course() {
  local dir=$1 bring_in=$2
  cp -R "$example" "$dir"
  rm -rf "$dir/build"
  grep -q '^find_package(derivcheck 0.1 REQUIRED)$' "$dir/CMakeLists.txt" || fail "examples/course-repo/CMakeLists.txt has no find_package(derivcheck 0.1 REQUIRED) line"
  sed -i "s|^find_package(derivcheck 0.1 REQUIRED)\$|$bring_in|" "$dir/CMakeLists.txt"
  if [ $junit = 0 ]; then
    grep -q ' REPORT junit' "$dir/CMakeLists.txt" || fail "examples/course-repo/CMakeLists.txt has no REPORT junit"
    sed -i 's/ REPORT junit//' "$dir/CMakeLists.txt"
  fi
}

# Runs the course's CTest in $1 (log: $1/ctest.log, CTest's own JUnit: $1/ctest-junit.xml) and
# checks that exactly the tests in $2 (space-separated) fail.
expect_failed() {
  local dir=$1 want=$2 got
  rm -f "$dir/Testing/Temporary/LastTestsFailed.log"
  (cd "$dir" && "$ctest" -j2 --output-on-failure --output-junit "$dir/ctest-junit.xml") >"$dir/ctest.log" 2>&1 || true
  got=$(sed 's/^[0-9]*://' "$dir/Testing/Temporary/LastTestsFailed.log" 2>/dev/null | sort | tr '\n' ' ' || true)
  if [ "${got% }" != "$want" ]; then
    cat "$dir/ctest.log" >&2
    fail "in $dir, failed tests were '${got% }', expected '$want'"
  fi
  grep -q 'testsuite' "$dir/ctest-junit.xml" || fail "ctest --output-junit wrote no $dir/ctest-junit.xml"
}

# Checks the course in $1, built in $2 with the derivcheck binary $3 (further arguments: for the
# configure step): first as copied, then with the broken files added.
check_course() {
  local course=$1 dir=$2 binary=$3
  step "$course: configuring, building and testing the course as copied"
  mkdir -p "$dir"
  run "$dir/configure.log" "$cmake" -S "$course" -B "$dir" -G "$generator" "${@:4}"
  run "$dir/build.log" "$cmake" --build "$dir" -j2
  [ -x "$binary" ] || fail "no $binary"
  grep -q "\"$binary\"" "$dir/CTestTestfile.cmake" || fail "the course's tests do not run $binary"
  [ "$(listed_tests "$dir" | tr '\n' ' ')" = "derivations/rotation derivations/slide_error " ] ||
    fail "ctest -N in $dir lists other tests than the course's two:$(listed_tests "$dir" | sed 's/^/ /' | tr -d '\n')"
  expect_failed "$dir" ""
  if [ $junit = 1 ]; then
    for t in rotation slide_error; do
      grep -q '<testsuites' "$dir/derivcheck-junit/derivations.$t.xml" 2>/dev/null || fail "no JUnit file $dir/derivcheck-junit/derivations.$t.xml"
    done
  fi

  step "$course: adding derivations/broken.deriv (false on purpose) and known_broken/ (EXPECT fail)"
  cp "$here/broken.deriv" "$course/derivations/"
  mkdir "$course/known_broken"
  cp "$here/broken.deriv" "$here/bad_input.deriv" "$course/known_broken/"
  printf '%s\n' "# Known-broken files: a test passes while derivcheck exits 1 for it, and never on 65." \
    "derivcheck_add_tests(DIRECTORY known_broken EXPECT fail)" >>"$course/CMakeLists.txt"
  run "$dir/build2.log" "$cmake" --build "$dir" -j2
  # broken fails as EXPECT pass and passes as EXPECT fail; bad_input (exit 65) fails even so.
  expect_failed "$dir" "derivations/broken known_broken/bad_input"
  local line
  line=$(grep -n 'false on purpose' "$here/broken.deriv" | cut -d: -f1)
  if [ $junit = 1 ]; then
    local xml="$dir/derivcheck-junit/derivations.broken.xml"
    grep -qE "<failure message=\"step 2, derivations/broken.deriv:$line:[0-9]+: refuted\"" "$xml" 2>/dev/null ||
      { cat "$xml" >&2 || true; fail "$xml has no failure 'step 2, derivations/broken.deriv:$line:COLUMN: refuted'"; }
    grep -qE "<testcase [^>]*name=\"binomial\" [^>]*line=\"$line\"" "$xml" ||
      fail "$xml: the failing block's testcase is not at its failing step's line $line"
    grep -q 'name="binomial"' "$xml" || fail "$xml does not name the block binomial"
  fi
  grep -qE "step 2, derivations/broken.deriv:$line:[0-9]+: refuted" "$dir/ctest.log" ||
    { cat "$dir/ctest.log" >&2; fail "the output of derivations/broken does not name 'step 2, derivations/broken.deriv:$line:COLUMN: refuted'"; }
  grep -q 'derivcheck exited 65' "$dir/ctest.log" ||
    { cat "$dir/ctest.log" >&2; fail "known_broken/bad_input did not fail as bad input"; }
}

# --- 2. find_package from the install prefix ---------------------------------------------------
make_course "$work/course" "find_package(derivcheck 0.1 REQUIRED)"
check_course "$work/course" "$work/course-build" "$derivcheck" "-DCMAKE_PREFIX_PATH=$prefix"

# SameMinorVersion: a request for 0.0 is refused by 0.1 (SameMajorVersion would accept it, as it
# would accept 0.2 for a request for 0.1).
mkdir "$work/other-minor"
printf '%s\n' "cmake_minimum_required(VERSION 3.21)" "project(other_minor LANGUAGES NONE)" \
  "find_package(derivcheck 0.0 QUIET)" 'if(derivcheck_FOUND)' '  message(FATAL_ERROR "derivcheck 0.1 accepted a request for 0.0")' 'endif()' \
  >"$work/other-minor/CMakeLists.txt"
run "$work/other-minor.log" "$cmake" -S "$work/other-minor" -B "$work/other-minor/build" -G "$generator" "-DCMAKE_PREFIX_PATH=$prefix"

# --- 3. add_subdirectory (vendored) ------------------------------------------------------------
make_course "$work/vendored" "add_subdirectory($src derivcheck)"
check_course "$work/vendored" "$work/vendored-build" "$work/vendored-build/derivcheck/src/cli/derivcheck" \
  "${vendored_args[@]}"
step "done: both ways work"
