#!/usr/bin/env bash
# Outputs end to end: "-" is standard output for every report and for latex -o; a FIFO, a
# device or /dev/stdout is written into, never renamed over (as root the rename would replace
# the link /dev/stdout with a regular file); regular files are still replaced atomically.
#   outputs_cli_test.sh DERIVCHECK PROBE SCHEMA SOURCE_DIR
set -uo pipefail
derivcheck=$1 probe=$2 schema=$3 src=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
mixed="$src/tests/cli/reports/mixed.deriv"   # one block not met: exit 1
stdout_type() { stat -c %F /dev/stdout 2>/dev/null; }
before=$(stat -c %F /dev/stdout)

# 1. --report json=- and junit=-: stdout is the report alone; the console goes to stderr.
timeout 60 "$derivcheck" check --color=never "$mixed" --report json=- >"$tmp/out.json" 2>"$tmp/err"
rc=$?
[ "$rc" = 1 ] || fail "--report json=-: exit $rc, expected 1: $(cat "$tmp/err")"
"$probe" json "$tmp/out.json" "$schema" >"$tmp/probe" 2>&1 || fail "--report json=-: stdout is not the report: $(head -c 300 "$tmp/out.json")"
grep -q "^summary: " "$tmp/err" || fail "--report json=-: the console's summary is not on stderr"
timeout 60 "$derivcheck" check --color=never "$mixed" --report junit=- >"$tmp/out.xml" 2>"$tmp/err"
"$probe" junit "$tmp/out.xml" >"$tmp/probe" 2>&1 || fail "--report junit=-: stdout is not the report: $(head -c 300 "$tmp/out.xml")"

# 2. --report json=/dev/stdout into a pipe, and into a redirected file: /dev/stdout stays.
timeout 60 "$derivcheck" check --color=never "$mixed" --report json=/dev/stdout 2>"$tmp/err" | cat >"$tmp/piped.json"
"$probe" json "$tmp/piped.json" "$schema" >"$tmp/probe" 2>&1 || fail "json=/dev/stdout into a pipe: $(head -c 300 "$tmp/piped.json")"
timeout 60 "$derivcheck" check --color=never "$mixed" --report json=/dev/stdout >"$tmp/redirected.json" 2>"$tmp/err"
"$probe" json "$tmp/redirected.json" "$schema" >"$tmp/probe" 2>&1 ||
  fail "json=/dev/stdout into a file: $(head -c 300 "$tmp/redirected.json")"
[ "$(stat -c %F /dev/stdout)" = "$before" ] || fail "/dev/stdout was '$before', is now '$(stat -c %F /dev/stdout)'"
ls /dev/stdout.tmp.* >/dev/null 2>&1 && fail "temporary files left in /dev: $(ls /dev/stdout.tmp.*)"

# 3. A FIFO is written into (with a reader at the other end) and stays a FIFO.
mkfifo "$tmp/report.fifo"
cat "$tmp/report.fifo" >"$tmp/from_fifo.json" &
reader=$!
timeout 60 "$derivcheck" check --color=never "$mixed" --report "json=$tmp/report.fifo" >/dev/null 2>"$tmp/err"
rc=$?
wait "$reader"
[ "$rc" = 1 ] || fail "--report json=FIFO: exit $rc: $(cat "$tmp/err")"
[ -p "$tmp/report.fifo" ] || fail "the FIFO was replaced by a $(stat -c %F "$tmp/report.fifo")"
"$probe" json "$tmp/from_fifo.json" "$schema" >"$tmp/probe" 2>&1 || fail "the FIFO's reader did not get the report"

# 4. A character device: written into, and it stays a device.
timeout 60 "$derivcheck" check "$mixed" --report json=/dev/null --report junit="$tmp/r.xml" >/dev/null 2>"$tmp/err"
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
[ -s "$tmp/r.xml" ] || fail "the regular report next to /dev/null was not written"

# 5. latex -o -: the document alone on stdout; without --standalone the fragments, one after the other.
timeout 60 "$derivcheck" latex "$mixed" --standalone -o - >"$tmp/doc.tex" 2>"$tmp/err"
rc=$?
[ "$rc" = 1 ] || fail "latex --standalone -o -: exit $rc: $(cat "$tmp/err")"
grep -q '^\\documentclass' "$tmp/doc.tex" || fail "latex -o -: no \\documentclass on stdout: $(head -3 "$tmp/doc.tex")"
head -1 "$tmp/doc.tex" | grep -q '^%' || fail "latex -o -: stdout does not start with the document: $(head -3 "$tmp/doc.tex")"
grep -q '^summary: ' "$tmp/doc.tex" && fail "latex -o -: the console's text is mixed into the document"
grep -q '\\end{document}' "$tmp/doc.tex" || fail "latex -o -: no \\end{document}"
grep -q "wrote standard output" "$tmp/err" || fail "latex -o -: the message is not on stderr: $(cat "$tmp/err")"
timeout 60 "$derivcheck" latex "$mixed" -o - >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" = 1 ] || fail "latex -o - without --standalone: exit $rc, expected 1: $(cat "$tmp/err")"
[ "$(grep -c '^% ---- mixed-.*\.tex$' "$tmp/out")" = 3 ] || fail "latex -o -: not the 3 fragments on stdout: $(head -3 "$tmp/out")"
head -1 "$tmp/out" | grep -q '^% ---- ' || fail "latex -o -: stdout does not start with a fragment"
grep -q '^summary: ' "$tmp/out" && fail "latex -o -: the console's text is mixed into the fragments"
grep -q "wrote 3 fragments to standard output" "$tmp/err" || fail "latex -o - fragments: the message is not on stderr: $(cat "$tmp/err")"

# 6. expand -o -: the block on stdout.
timeout 60 "$derivcheck" expand "$src/derivations/reflections.deriv" --expr 'pure(n)*pure(p)*pure(n)' -o - >"$tmp/e.deriv" 2>"$tmp/err"
rc=$?
[ "$rc" = 0 ] || fail "expand -o -: exit $rc: $(cat "$tmp/err")"
diff -u "$src/tests/golden/expand/reflection.deriv" "$tmp/e.deriv" >&2 || fail "expand -o - differs from the golden block"

[ "$fails" = 0 ] || { echo "$fails failures" >&2; exit 1; }
echo "outputs: all cases passed"
