#!/usr/bin/env bash
# derivcheck tex as a user runs it: the example slides pass; a deck with unread displays lists
# them (W601, a failure only with --strict) and fails on its false line, at the .tex line of its
# '='; --format gcc and the reports point into the .tex file; bad inputs get their own errors.
#   tex_cli_test.sh DERIVCHECK SOURCE_DIR
set -uo pipefail
derivcheck=$(realpath "$1") src=$(realpath "$2")
source "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.sh"
cd "$src" || exit 2

out=$("$derivcheck" tex --color=never examples/slides/*.tex 2>&1); code=$?
[ "$code" -eq 0 ] || fail "examples: exit $code: $out"
grep -q '^  displays: 12 found, 12 checked, 0 not understood, 0 skipped by the author$' <<<"$out" || fail "examples: counts: $out"
grep -q 'examples/slides/rotation_matrix.tex:36:8: proved, using unit' <<<"$out" || fail "examples: the starred step: $out"
grep -q 'W402' <<<"$out" && fail "examples: a star's citations of assumptions it did not need are noted: $out"
grep -q '          read as: q\*pure(p)\*conj(q) = (q0, v)\*(0, p)\*(q0, -v)$' <<<"$out" || fail "examples: no reading: $out"

out=$("$derivcheck" tex --color=never tests/tex/unread.tex 2>&1); code=$?
[ "$code" -eq 1 ] || fail "unread.tex: exit $code (expected 1: the false line)"
grep -q '^tests/tex/unread.tex:8:29: warning: display not understood: .\\myproduct. is not understood here \[W601\]$' <<<"$out" \
  || fail "unread.tex: the unknown macro: $out"
grep -q "^tests/tex/unread.tex:9:.*display not understood: no '=' in this display" <<<"$out" || fail "unread.tex: no '=': $out"
grep -q '^  displays: 4 found, 1 checked, 2 not understood, 1 skipped by the author$' <<<"$out" || fail "unread.tex: counts: $out"
grep -q 'tests/tex/unread.tex:16:27: refuted' <<<"$out" || fail "unread.tex: the false line: $out"
"$derivcheck" tex --strict tests/tex/unread.tex >/dev/null 2>&1; code=$?
[ "$code" -eq 1 ] || fail "--strict: exit $code"

# --strict fails on an unread display even where every checked line holds
sed '/A false line/,/end{frame}/d' tests/tex/unread.tex > "$tmp/only_unread.tex"
"$derivcheck" tex "$tmp/only_unread.tex" >/dev/null 2>&1; code=$?
[ "$code" -eq 0 ] || fail "unread displays alone: exit $code without --strict"
"$derivcheck" tex --strict "$tmp/only_unread.tex" >/dev/null 2>&1; code=$?
[ "$code" -eq 1 ] || fail "unread displays alone: exit $code with --strict"

out=$("$derivcheck" tex --format gcc tests/tex/unread.tex 2>&1)
grep -q '^tests/tex/unread.tex:16:27: error: ' <<<"$out" || fail "--format gcc: $out"

"$derivcheck" tex tests/tex/unread.tex --report json="$tmp/r.json" >/dev/null 2>&1
python3 - "$tmp/r.json" <<'PY' || fail "JSON report"
import json, sys
f = json.load(open(sys.argv[1]))["files"][0]
assert f["displays"] == {"found": 4, "checked": 1, "not_understood": 2, "skipped": 1}, f["displays"]
assert [(d["code"], d["line"]) for d in f["diagnostics"]] == [("W601", 8), ("W601", 9)], f["diagnostics"]
step = f["blocks"][0]["steps"][1]
assert (step["line"], step["column"], step["verdict"]) == (16, 27, "refuted"), step
PY

# a lecturer's Beamer as written in practice: every display read and checked
out=$("$derivcheck" tex --color=never tests/tex/lecture.tex 2>&1); code=$?
[ "$code" -eq 0 ] || fail "lecture.tex: exit $code: $out"
grep -q '^  displays: 4 found, 4 checked, 0 not understood, 0 skipped by the author$' <<<"$out" || fail "lecture.tex: $out"
grep -q 'read as: (q)\*conj((q)) = 1$' <<<"$out" || fail "lecture.tex: the second equation of the align*: $out"
grep -q 'summary: 1 file, 5 blocks: 5 as expected' <<<"$out" || fail "lecture.tex: summary: $out"

# --annotate: a mark per checked row, a footnote per step not proved, the rest unchanged
"$derivcheck" tex examples/slides/rotation_matrix.tex --annotate "$tmp/annotated.tex" >/dev/null 2>&1; code=$?
[ "$code" -eq 0 ] || fail "--annotate: exit $code"
[ "$(grep -o 'tag\*{\\dcproved' "$tmp/annotated.tex" | wc -l)" -eq 16 ] || fail "--annotate: expected 16 rows marked proved: $(grep -c tag "$tmp/annotated.tex")"
grep -q 'tag\*{\\dcrefuted}\\end{equation}\\footnote{derivcheck: line 44: refuted at q0 = 1' "$tmp/annotated.tex" \
  || fail "--annotate: the refuted general form has no mark and footnote"
python3 - "$tmp/annotated.tex" examples/slides/rotation_matrix.tex <<'PY' || fail "--annotate changed more than the marks"
import re, sys
annotated, original = open(sys.argv[1]).read(), open(sys.argv[2]).read()
annotated = re.sub(r"% marks added by derivcheck tex --annotate\n(\\providecommand\{\\dc\w+\}\{[^\n]*\}\n){3}", "", annotated)
annotated = re.sub(r" \\tag\*\{(\\dc\w+(\\,)?)+\}", "", annotated)
annotated = re.sub(r"\\footnote\{derivcheck: [^}]*\}", "", annotated)
assert annotated == original, "the copy differs from the source beyond the marks"
PY
"$derivcheck" tex examples/slides/*.tex --annotate "$tmp/two.tex" >/dev/null 2>&1; code=$?
[ "$code" -eq 2 ] || fail "--annotate with two inputs: exit $code, expected 2"
[ -e "$tmp/two.tex" ] && fail "--annotate with two inputs wrote a file"

out=$("$derivcheck" tex missing.tex 2>&1); code=$?
[ "$code" -eq 65 ] || fail "missing file: exit $code"
grep -q 'missing.tex: error: cannot read file: No such file or directory \[E501\]' <<<"$out" || fail "missing: $out"
out=$("$derivcheck" tex derivations/rotation_unit.deriv 2>&1); code=$?
[ "$code" -eq 65 ] || fail "a .deriv given to tex: exit $code"
grep -q 'not a LaTeX file.*derivcheck check reads it \[E503\]' <<<"$out" || fail ".deriv to tex: $out"

finish "tex"
