#!/usr/bin/env bash
# Raw TeX end to end (docs/latex.md, "Raw TeX"): notation strings and emit titles that try to
# read files, run code, loop or break the document are refused (exit 65, E213 at file:line:col),
# and everything the allowlist lets through compiles with pdflatex -no-shell-escape in bounded
# time and shows no file contents in pdftotext:
#   1. injections, each in a notation and in an emit title: refused, nothing written;
#   2. every allowlisted command in each of its uses (tex_examples): compiles;
#   3. random strings over TeX's special characters and commands, and over the allowlist's own
#      pieces: refused, or they compile;
#   4. --unsafe-tex trusts the TeX (and then the same notation does read the file, which shows
#      that the secret-file check of 2 and 3 would see a leak).
#   raw_tex_test.sh DERIVCHECK TEX_EXAMPLES
set -uo pipefail
derivcheck=$(realpath "$1")
examples=$(realpath "$2")
for tool in pdflatex pdftotext timeout; do
  command -v "$tool" >/dev/null || { echo "raw_tex_test.sh: $tool not found; run scripts/install-deps.sh" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

secret="$tmp/hidden.txt"
echo "ZQXSECRETWORDXQZ" >"$secret"

# A .deriv string literal for a TeX string: \ -> \\, " -> \" (lexer.cpp's escapes).
deriv_string() {
  local s=$1
  s=${s//\\/\\\\}
  s=${s//\"/\\\"}
  printf '"%s"' "$s"
}

# compile DOC.tex: pdflatex as a course's CI runs it, bounded in time; false if it fails.
compile() {
  (cd "$(dirname "$1")" && timeout 120 pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error \
    "$(basename "$1")" >/dev/null 2>&1)
}

# leaks PDF: the secret's contents are in the PDF's text (math spaces letters: compare without spaces).
leaks() { local text; text=$(pdftotext "$1" - 2>/dev/null | tr -d '[:space:]'); grep -q SECRETWORD <<<"$text"; }

# 1. injections: refused in a notation and in an emit title, at line 2, nothing written
injections=(
  '\newread\r\UseName{openin}\r=SECRET \UseName{read}\r to\z \z'
  '\text{\UseName{input}{SECRET}}'
  '\UseName{input}{SECRET}'
  '\csname input\endcsname{SECRET}'
  '\input{SECRET}'
  '\input SECRET '
  '\openin1=SECRET'
  '\immediate\write18{cat SECRET}'
  '\write-1{x}'
  '\directlua{tex.print(io.open("SECRET"):read())}'
  '\luaexec{x}'
  '\def\x{\x}\x'
  '\edef\x{\x}\x'
  '\let\x\input \x{SECRET}'
  '\catcode`\~=0 ~input{SECRET}'
  '^^5cinput{SECRET}'
  'x^^5cinput{SECRET}'
  '\expandafter\input\expandafter{SECRET}'
  '\lowercase{\INPUT{SECRET}}'
  '\scantokens{\input{SECRET}}'
  '\pdffiledump length 100{SECRET}'
  '\IfFileExists{SECRET}{a}{b}'
  '\verb|SECRET|'
  '\text{a}\input{SECRET}'
  '\mathbf{\input{SECRET}}'
  '\mathbf{q'
  'q}'
  '\left( q'
  'x % comment'
  '#1'
  '$\input{SECRET}$'
  'a & b'
  '\\ x'
  'x^2^3'
)
for inj in "${injections[@]}"; do
  tex=${inj//SECRET/$secret}
  for form in notation emit; do
    if [ "$form" = notation ]; then
      printf 'real a\nnotation a %s\nclaim c:\n  a = a\nend\n' "$(deriv_string "$tex")" >"$tmp/inj.deriv"
    else
      printf 'real a\nemit e %s = a\n' "$(deriv_string "$tex")" >"$tmp/inj.deriv"
    fi
    (cd "$tmp" && "$derivcheck" latex inj.deriv --standalone -o inj.tex >out 2>&1)
    code=$?
    [ "$code" = 65 ] || fail "$form $inj: exit $code, expected 65: $(cat "$tmp/out")"
    grep -q '^inj.deriv:2:[0-9]*: error: invalid .*\[E213\]' "$tmp/out" || fail "$form $inj: no E213 at line 2: $(cat "$tmp/out")"
    [ ! -e "$tmp/inj.tex" ] || fail "$form $inj: a document was written"
    rm -f "$tmp/inj.tex"
  done
done
echo "injections: ${#injections[@]} refused, in a notation and in an emit title"

# 2. every allowlisted command, in each of its uses, compiles (one file, one claim each)
mkdir -p "$tmp/allow"
n=0
{
  "$examples" | while IFS= read -r ex; do
    n=$((n + 1))
    printf 'real n%d\nnotation n%d %s\nclaim c%d:\n  n%d = n%d\nend\n' "$n" "$n" "$(deriv_string "$ex")" "$n" "$n" "$n"
  done
} >"$tmp/allow/examples.deriv"
count=$(grep -c '^claim' "$tmp/allow/examples.deriv")
[ "$count" -gt 500 ] || fail "only $count allowlist examples"
(cd "$tmp/allow" && "$derivcheck" latex examples.deriv --standalone -o examples.tex >out 2>&1) ||
  fail "allowlist examples: derivcheck exit $?: $(head -20 "$tmp/allow/out")"
if compile "$tmp/allow/examples.tex"; then
  echo "allowlist: $count uses of the allowed commands compile"
else
  fail "the allowlist examples do not compile: $(grep -A6 '^!' "$tmp/allow/examples.log" | head -20)"
fi

# 3. random strings (seeded): refused, or typeset and compiled in bounded time, with no leak.
# fuzz NAME COUNT MIN_ACCEPTED ATOM...: COUNT strings of 1-7 atoms, one file each.
fuzz() {
  local name=$1 count=$2 min=$3
  shift 3
  local atoms=("$@") dir="$tmp/$name" i k s code refused accepted
  mkdir -p "$dir"
  for ((i = 0; i < count; i++)); do
    s=""
    for ((k = 0; k < 1 + RANDOM % 7; k++)); do s+=${atoms[RANDOM % ${#atoms[@]}]}; done
    s=${s//SECRET/$secret}
    [ -n "${s// /}" ] || s="x"
    printf 'real a\nnotation a %s\nclaim c:\n  a^2 = a*a\nend\n' "$(deriv_string "$s")" >"$dir/f$i.deriv"
  done
  (cd "$dir" && "$derivcheck" latex . --standalone -o "../$name.tex" >"../$name.out" 2>&1)
  code=$?
  [ "$code" = 65 ] || [ "$code" = 0 ] || fail "$name: derivcheck exit $code: $(tail -5 "$tmp/$name.out")"
  refused=$(grep -c 'has errors; its blocks are not typeset' "$tmp/$name.out")
  accepted=$((count - refused))
  [ "$accepted" -ge "$min" ] || fail "$name: only $accepted of $count strings accepted; the generator no longer reaches the allowlist"
  if compile "$tmp/$name.tex"; then
    leaks "$tmp/$name.pdf" && fail "$name: the PDF shows the secret file's contents"
    echo "$name: $accepted of $count random strings accepted and compiled, $refused refused"
  else
    fail "$name: an accepted string does not compile (or pdflatex ran over 120 s): $(grep -A6 '^!' "$tmp/$name.log" | head -20)"
  fi
}
RANDOM=${FUZZ_SEED:-2026}  # FUZZ_SEED=N explores other strings
# TeX's special characters and the commands of injections
fuzz fuzz-special 600 30 '\' '{' '}' '^' '_' "'" '$' '&' '#' '%' '~' '[' ']' '(' ')' 'x' '1' ' ' '"' '@' '|' '^^' \
  '\left' '\right' '\frac' '\text' '\sqrt' '\mathbf' '\alpha' '\,' '\{' '\}' '\|' '\big' '\sum' \
  '\input' '\csname' '\endcsname' '\def' '\UseName' '\catcode' '\openin' '\write' '\directlua' 'SECRET'
grep -q 'error: invalid notation string' "$tmp/fuzz-special.out" || fail "fuzz-special: no refusal reported"
# the allowlist's own pieces, where a mismatch between the validator and TeX would hide
fuzz fuzz-math 300 60 '{' '}' '^' '_' "'" '[' ']' '(' ')' 'x' '1' ' ' '|' '.' '\left' '\right' '\frac' '\text' \
  '\sqrt' '\mathbf' '\bar' '\alpha' '\,' '\{' '\}' '\|' '\big' '\sum' '\sin' '\operatorname' '\overset' '\dots' \
  '\int' '\hat' '\vec' '\langle' '\binom' '\text{a b}' '\left(' '\right)' '\prime'

# 4. --unsafe-tex: trusted TeX passes (check and latex), what breaks the document still does not
printf 'real a\nnotation a %s\nclaim c:\n  a = a\nend\n' "$(deriv_string "\\text{\\input{$secret}}")" >"$tmp/trusted.deriv"
(cd "$tmp" && "$derivcheck" check trusted.deriv >/dev/null 2>&1)
[ $? = 65 ] || fail "check without --unsafe-tex accepted \\input"
(cd "$tmp" && "$derivcheck" check --unsafe-tex trusted.deriv >/dev/null 2>&1) || fail "check --unsafe-tex: exit $?"
(cd "$tmp" && "$derivcheck" latex --unsafe-tex trusted.deriv --standalone -o trusted.tex >out 2>&1) ||
  fail "latex --unsafe-tex: exit $?: $(cat "$tmp/out")"
if compile "$tmp/trusted.tex"; then
  leaks "$tmp/trusted.pdf" || fail "positive control: under --unsafe-tex \\input did not show the file; the leak check sees nothing"
else
  fail "the --unsafe-tex document does not compile"
fi
printf 'real a\nnotation a "x%% y"\nclaim c:\n  a = a\nend\n' >"$tmp/comment.deriv"
(cd "$tmp" && "$derivcheck" check --unsafe-tex comment.deriv >out 2>&1)
[ $? = 65 ] && grep -q "'%' would comment out" "$tmp/out" || fail "--unsafe-tex accepted a %: $(cat "$tmp/out")"
"$derivcheck" latex --unsafe-tex "$tmp/trusted.deriv" --standalone --mark '\input{x}' -o "$tmp/mark.tex" >/dev/null 2>&1 ||
  fail "--unsafe-tex does not apply to --mark"

[ -n "${KEEP_TMP:-}" ] && cp -r "$tmp" "$KEEP_TMP"
[ "$fails" = 0 ] && echo "raw_tex_test: all checks passed"
exit $((fails > 0))
