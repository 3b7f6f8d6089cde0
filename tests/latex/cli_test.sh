#!/usr/bin/env bash
# The latex subcommand end to end: the files it writes equal the golden files byte for byte
# (with DERIVCHECK_UPDATE_GOLDEN=1 it rewrites them instead), bad input writes nothing and
# leaves an existing file alone, injection attempts are refused, nothing half-written remains.
#   cli_test.sh DERIVCHECK GOLDEN_DIR
set -uo pipefail
derivcheck=$1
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

[ "$fails" = 0 ] && echo "cli_test: all checks passed"
exit $((fails > 0))
