#!/usr/bin/env bash
# Inputs end to end: every input that cannot be read is reported with E501 and why, the run
# exits 65, the readable files are still checked, and nothing is read without bound or waited
# for (/dev/zero, a FIFO, a file above --max-input-bytes).
#   inputs_cli_test.sh DERIVCHECK PROBE SCHEMA
set -uo pipefail
derivcheck=$1 probe=$2 schema=$3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

good='real a
claim fine:
  a + a = 2*a
end'

# 1. A directory whose broken entries were skipped silently (exit 0) before.
d="$tmp/dir"
mkdir -p "$d/sub"
printf '%s\n' "$good" >"$d/good.deriv"
printf '%s\n' "$good" >"$d/sub/also_good.deriv"
ln -s "$d/nowhere.deriv" "$d/dangling.deriv"
ln -s loop.deriv "$d/loop.deriv"
mkfifo "$d/fifo.deriv"
printf 'real a\nclaim c:\n  a = a \xff\nend\n' >"$d/latin1.deriv"
printf '\xef\xbb\xbf%s\n' "$good" >"$d/bom.deriv"  # a byte order mark is skipped: this file is fine
run check --color=never --report "json=$tmp/r.json" --report "junit=$tmp/r.xml" "$d"
expect_rc 65 "check a directory with unreadable entries"
expect_in "$d/dangling.deriv: error: cannot read file: No such file or directory [E501]" "$out" "dangling link"
expect_in "$d/loop.deriv: error: cannot read file: Too many levels of symbolic links [E501]" "$out" "symlink loop"
expect_in "$d/fifo.deriv: error: cannot read file: not a regular file [E501]" "$out" "FIFO"
expect_in "$d/latin1.deriv: error: cannot read file: not UTF-8 (line 3, column 9) [E501]" "$out" "not UTF-8"
expect_in "✓ claim fine" "$out" "the readable files are still checked"
expect_in "summary: 7 files, 3 blocks: 3 as expected, 0 not;" "$out" "summary"
"$probe" json "$tmp/r.json" "$schema" >"$tmp/probe" 2>&1 || fail "r.json does not validate: $(cat "$tmp/probe")"
python3 - "$tmp/r.json" "$d" <<'PY' || fail "JSON report: E501 diagnostics"
import json, sys
report, d = json.load(open(sys.argv[1])), sys.argv[2]
diags = {f["path"]: f["diagnostics"] for f in report["files"]}
want = {"dangling.deriv": "cannot read file: No such file or directory",
        "loop.deriv": "cannot read file: Too many levels of symbolic links",
        "fifo.deriv": "cannot read file: not a regular file",
        "latin1.deriv": "cannot read file: not UTF-8 (line 3, column 9)"}
for name, message in want.items():
    got = diags[d + "/" + name]
    assert [(x["code"], x["message"], x["line"]) for x in got] == [("E501", message, None)], (name, got)
assert diags[d + "/bom.deriv"] == [], diags[d + "/bom.deriv"]
PY
grep -qF 'type="E501">'"$d"'/fifo.deriv: error: cannot read file: not a regular file [E501]' "$tmp/r.xml" ||
  fail "JUnit report: no E501 error for the FIFO"

# 2. Devices and FIFOs named on the command line are refused at once, never read.
run check /dev/zero
expect_rc 65 "check /dev/zero"
expect_in "/dev/zero: error: cannot read file: not a regular file [E501]" "$out" "/dev/zero"
mkfifo "$tmp/f"
run check "$tmp/f"
expect_rc 65 "check a FIFO without a writer"
expect_in "$tmp/f: error: cannot read file: not a regular file [E501]" "$out" "FIFO argument"
run check "$tmp"/missing.deriv
expect_rc 65 "check a missing file"
expect_in "$tmp/missing.deriv: error: cannot read file: No such file or directory [E501]" "$out" "missing file"

# 3. The size limit: 4 MiB by default, --max-input-bytes N; checked before reading.
head -c 5000000 /dev/zero | tr '\0' '\n' >"$tmp/huge.deriv"
run check "$tmp/huge.deriv"
expect_rc 65 "check a 5 MB file"
expect_in "$tmp/huge.deriv: error: cannot read file: too large (5000000 bytes; the limit is 4194304, --max-input-bytes) [E501]" "$out" "default limit"
run check --max-input-bytes 5000000 "$tmp/huge.deriv"
[ "$rc" != 65 ] || ! grep -q E501 <<<"$out" || fail "--max-input-bytes 5000000 still refuses a 5000000-byte file: $out"
printf '%s\n' "$good" >"$tmp/small.deriv"
run check --max-input-bytes 10 "$tmp/small.deriv"
expect_rc 65 "--max-input-bytes 10"
expect_in "too large (37 bytes; the limit is 10, --max-input-bytes) [E501]" "$out" "--max-input-bytes 10"
run latex --max-input-bytes 10 "$tmp/small.deriv" --standalone -o "$tmp/x.tex"
expect_rc 65 "latex --max-input-bytes 10"
run expand --max-input-bytes 10 "$tmp/small.deriv" --expr 'a*a'
expect_rc 65 "expand --max-input-bytes 10"
expect_in "$tmp/small.deriv: error: cannot read file: too large (37 bytes; the limit is 10, --max-input-bytes) [E501]" "$err" "expand E501"
run check --max-input-bytes 0 "$tmp/small.deriv"
expect_rc 2 "--max-input-bytes 0"

# 4. Permissions. Root reads everything, so as root the test drops the capabilities that let
# it (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH) for the derivcheck process.
p="$tmp/perm"
mkdir -p "$p/locked"
printf '%s\n' "$good" >"$p/good.deriv"
printf '%s\n' "$good" >"$p/secret.deriv"
printf '%s\n' "$good" >"$p/locked/hidden.deriv"
chmod 000 "$p/secret.deriv" "$p/locked"
as_user=()
if [ "$(id -u)" = 0 ]; then
  if setpriv --bounding-set -dac_override,-dac_read_search true 2>/dev/null; then
    as_user=(setpriv --bounding-set -dac_override,-dac_read_search)
  else
    echo "SKIPPED: permission cases (running as root, and setpriv cannot drop CAP_DAC_OVERRIDE here)"
    as_user=(skip)
  fi
fi
if [ "${as_user[0]:-}" != skip ]; then
  timeout 20 "${as_user[@]}" "$derivcheck" check --color=never "$p" >"$tmp/out" 2>"$tmp/err"
  rc=$? out=$(cat "$tmp/out") err=$(cat "$tmp/err")
  expect_rc 65 "check a directory with an unreadable file and subdirectory"
  expect_in "$p/secret.deriv: error: cannot read file: Permission denied [E501]" "$out" "EACCES file"
  expect_in "$p/locked: error: cannot read directory: Permission denied [E501]" "$out" "EACCES directory"
  expect_in "✓ claim fine" "$out" "the readable file is still checked"
fi

finish inputs
