#!/usr/bin/env bash
# The latex subcommand end to end: the files it writes equal the golden files byte for byte
# (with DERIVCHECK_UPDATE_GOLDEN=1 it rewrites them instead), bad input writes nothing and
# leaves an existing file alone, injection attempts are refused, nothing half-written remains;
# -o - is standard output, --mark's note repeats its symbol, a file with a typo does not stop
# the others, the fragment directory is replaced whole or not at all.
#   cli_test.sh DERIVCHECK GOLDEN_DIR
set -uo pipefail
derivcheck=$(realpath "$1")
golden=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
same() {  # same GOLDEN ACTUAL
  if [ "${DERIVCHECK_UPDATE_GOLDEN:-}" = 1 ]; then cp "$2" "$1"; return; fi
  diff -u "$1" "$2" >"$tmp/diff" || { cat "$tmp/diff" >&2; fail "$2 differs from $1; review, then run scripts/update-golden"; }
}

cd "$golden"
# 1. standalone and fragments equal the golden files
"$derivcheck" latex rotation.deriv --standalone -o "$tmp/rotation.tex" >"$tmp/out" 2>&1 || fail "standalone exit $?: $(cat "$tmp/out")"
same rotation.tex "$tmp/rotation.tex"
"$derivcheck" latex rotation.deriv -o "$tmp/fragments" >"$tmp/out" 2>&1 || fail "fragments exit $?: $(cat "$tmp/out")"
for f in fragments/*.tex; do same "$f" "$tmp/$f"; done
[ "$(ls "$tmp/fragments" | wc -l)" = "$(ls fragments | wc -l)" ] || fail "fragment count differs"
# deterministic: a second run gives the same bytes
"$derivcheck" latex rotation.deriv --standalone -o "$tmp/again.tex" >/dev/null 2>&1
cmp -s "$tmp/rotation.tex" "$tmp/again.tex" || fail "two runs differ"

# 2. bad input: exit 65, nothing written, an existing file untouched
cat >"$tmp/inject.deriv" <<'DERIV'
real a
notation a "\input{/etc/passwd}"
claim c "Title \write18{rm -rf /}":
  a = a
end
DERIV
echo "previous" >"$tmp/keep.tex"
"$derivcheck" latex "$tmp/inject.deriv" --standalone -o "$tmp/keep.tex" >"$tmp/out" 2>&1
code=$?
[ "$code" = 65 ] || fail "injection: exit $code, expected 65"
grep -q 'E213' "$tmp/out" || fail "injection: no E213 diagnostic: $(cat "$tmp/out")"
[ "$(cat "$tmp/keep.tex")" = previous ] || fail "bad input overwrote the output file"
"$derivcheck" latex "$tmp/inject.deriv" -o "$tmp/none" >/dev/null 2>&1
[ ! -e "$tmp/none" ] || fail "bad input created the fragment directory"
ls -a "$tmp" | grep -q '\.tmp-' && fail "a temporary file was left behind"

# 3. a title is text: an injection attempt in it is printed, not executed
sed -i '/^notation/d' "$tmp/inject.deriv"
"$derivcheck" latex "$tmp/inject.deriv" --standalone -o "$tmp/title.tex" >/dev/null 2>&1 || fail "title: exit $?"
grep -qF 'Title \textbackslash{}write18\{rm -rf /\}' "$tmp/title.tex" || fail "title not escaped: $(grep subsection "$tmp/title.tex")"

# 4. usage errors: exit 2, nothing written
"$derivcheck" latex rotation.deriv --standalone --mark '\input{x}' -o "$tmp/mark.tex" >/dev/null 2>&1
[ $? = 2 ] || fail "--mark with \\input: expected exit 2"
[ ! -e "$tmp/mark.tex" ] || fail "--mark error wrote a file"
"$derivcheck" latex rotation.deriv --standalone -o "$tmp" >/dev/null 2>&1
[ $? = 2 ] || fail "--standalone -o DIR: expected exit 2"

# 5. a refuted block: exit 1, the document is written and says so
cat >"$tmp/wrong.deriv" <<'DERIV'
vector x, y
claim commute:
  pure(x)*pure(y) = pure(y)*pure(x)
end
DERIV
"$derivcheck" latex "$tmp/wrong.deriv" --standalone -o "$tmp/wrong.tex" >/dev/null 2>&1
[ $? = 1 ] || fail "refuted: expected exit 1"
grep -qF '\overset{\times}{\neq}' "$tmp/wrong.tex" || fail "refuted step not marked"

# 6. -o - writes to standard output, the messages go to stderr: the document, or the fragments
# one after the other, each after "% ---- NAME" (split here, they equal the golden fragments)
"$derivcheck" latex rotation.deriv --standalone -o - >"$tmp/stdout.tex" 2>"$tmp/err" || fail "-o - standalone: exit $?"
same rotation.tex "$tmp/stdout.tex"
grep -q 'wrote standard output' "$tmp/err" || fail "-o -: the message is not on stderr: $(cat "$tmp/err")"
"$derivcheck" latex rotation.deriv -o - >"$tmp/stdout-fragments" 2>/dev/null || fail "-o - fragments: exit $?"
mkdir -p "$tmp/split"
awk -v dir="$tmp/split" '/^% ---- /{f=dir "/" $3; next} {print > f}' "$tmp/stdout-fragments"
[ "${DERIVCHECK_UPDATE_GOLDEN:-}" = 1 ] || diff -r fragments "$tmp/split" >&2 || fail "-o - fragments differ from fragments/"

# 7. --mark '\stackrel{*}{=}': the note under the block repeats only the symbol above it
"$derivcheck" latex marks.deriv --standalone --mark '\stackrel{*}{=}' -o "$tmp/stackrel.tex" >/dev/null 2>&1
[ $? = 1 ] || fail "--mark stackrel: expected exit 1 (marks.deriv has refuted steps)"
grep -qF '&\stackrel{*}{=}' "$tmp/stackrel.tex" || fail "--mark stackrel: the mark is not used"
grep -qF '{\footnotesize\noindent ${}^{*}$~' "$tmp/stackrel.tex" || fail "--mark stackrel: the note does not start with *"
grep -F 'footnotesize' "$tmp/stackrel.tex" | grep -qF 'stackrel' && fail "--mark stackrel: the note repeats the whole mark"

# 8. a file with a typo does not stop the others: they are written, the bad one is reported, exit 65
mkdir -p "$tmp/two"
cp rotation.deriv "$tmp/two/"
printf 'real a\nclaim typo:\n  a = = a\nend\n' >"$tmp/two/typo.deriv"
(cd "$tmp/two" && "$derivcheck" latex rotation.deriv typo.deriv -o frag >out 2>&1)
code=$?
[ "$code" = 65 ] || fail "typo: exit $code, expected 65"
grep -q '^typo.deriv:3:' "$tmp/two/out" || fail "typo: the error is not reported: $(cat "$tmp/two/out")"
grep -q 'typo.deriv has errors; its blocks are not typeset' "$tmp/two/out" || fail "typo: not reported as left out"
diff -r fragments "$tmp/two/frag" >&2 || fail "typo: the good file's fragments are not all there, or not only them"
(cd "$tmp/two" && "$derivcheck" latex rotation.deriv typo.deriv --standalone -o doc.tex >/dev/null 2>&1)
[ $? = 65 ] || fail "typo standalone: expected exit 65"
grep -q 'section\*{Rotation' "$tmp/two/doc.tex" && ! grep -q 'typo' "$tmp/two/doc.tex" ||
  fail "typo standalone: the document should hold rotation.deriv and not typo.deriv"
(cd "$tmp/two" && "$derivcheck" latex typo.deriv --standalone -o only-bad.tex >/dev/null 2>&1)
[ $? = 65 ] && [ ! -e "$tmp/two/only-bad.tex" ] || fail "no file typeset: something was written"

# 9. the fragment directory is replaced whole: a stale fragment goes, a foreign file stops it (exit 2)
cp fragments/rotation-RQ.tex "$tmp/two/frag/rotation-gone.tex"  # a generated fragment of a deleted block
(cd "$tmp/two" && "$derivcheck" latex rotation.deriv -o frag >/dev/null 2>&1) || fail "replace: exit $?"
[ ! -e "$tmp/two/frag/rotation-gone.tex" ] || fail "a stale fragment was not removed"
echo "my notes" >"$tmp/two/frag/notes.txt"
(cd "$tmp/two" && "$derivcheck" latex rotation.deriv -o frag >out 2>&1)
[ $? = 2 ] || fail "foreign file: expected exit 2"
grep -q 'holds files derivcheck did not write (notes.txt)' "$tmp/two/out" || fail "foreign file: $(cat "$tmp/two/out")"
[ "$(cat "$tmp/two/frag/notes.txt")" = "my notes" ] && diff -r -x notes.txt fragments "$tmp/two/frag" >/dev/null ||
  fail "foreign file: the directory was changed"
rm "$tmp/two/frag/notes.txt"

"$derivcheck" latex rotation.deriv -o "$tmp/new/sub/frag/" >/dev/null 2>&1 && diff -r fragments "$tmp/new/sub/frag" >/dev/null ||
  fail "-o with missing parent directories: the fragments are not written there"

# 10. all or nothing: a full disk (RLIMIT_FSIZE) while writing the fragments leaves the old ones
cp -r "$tmp/two/frag" "$tmp/two/before"
sed -i 's/notation q "\\mathbf{q}"/notation q "\\mathbf{Q}"/' "$tmp/two/rotation.deriv"  # every fragment changes
{ printf 'real zz\nderivation long_block:\n  zz\n'; for i in $(seq 150); do printf '  = zz + %d - %d\n' "$i" "$i"; done; printf 'end\n'; } \
  >>"$tmp/two/rotation.deriv"  # written last, larger than the 2 KiB limit below
(cd "$tmp/two" && trap '' XFSZ && ulimit -f 2 && exec "$derivcheck" latex rotation.deriv -o frag 2>&1 | cat >out)
[ $? = 65 ] || fail "full disk: expected exit 65"
grep -q 'E502' "$tmp/two/out" || fail "full disk: no E502: $(cat "$tmp/two/out")"
diff -r "$tmp/two/before" "$tmp/two/frag" >/dev/null || fail "full disk: old and new fragments are mixed"
ls -a "$tmp/two" | grep -q 'frag\.tmp-' && fail "full disk: the temporary directory was left behind"
(cd "$tmp/two" && "$derivcheck" latex rotation.deriv -o frag >/dev/null 2>&1) && grep -q 'mathbf{Q}' "$tmp/two/frag/rotation-rotation.tex" ||
  fail "after the full disk, a normal run does not write the new fragments"

[ "$fails" = 0 ] && echo "cli_test: all checks passed"
exit $((fails > 0))
