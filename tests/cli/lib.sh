# The shared part of the end-to-end bash tests, sourced after `set -uo pipefail` with
# `derivcheck` set to the binary under test:
#   tmp                   a scratch directory, removed on exit (made writable first, so that a
#                         test may leave unreadable files in it)
#   fail MESSAGE          counts a failure and says what it was; the test goes on
#   run ARGS...           derivcheck with a time limit (run_timeout, default 20 s); sets rc, out, err
#   expect_rc CODE WHAT   fails unless the last run exited with CODE
#   expect_in TEXT IN WHAT  fails unless TEXT is a substring of IN
#   finish NAME           exits 1 if anything failed, else says that NAME passed
tmp=$(mktemp -d)
trap 'chmod -R u+rwx "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
fails=0
run_timeout=${run_timeout:-20}
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
run() {
  timeout "$run_timeout" "$derivcheck" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  out=$(cat "$tmp/out") err=$(cat "$tmp/err")
}
expect_rc() { [ "$rc" = "$1" ] || fail "$2: exit $rc, expected $1 (124: timed out)
stdout: $out
stderr: $err"; }
expect_in() { grep -qF -- "$1" <<<"$2" || fail "$3: no line '$1' in:
$2"; }
finish() {
  [ "$fails" = 0 ] || { echo "$1: $fails failures" >&2; exit 1; }
  echo "$1: all cases passed"
}
