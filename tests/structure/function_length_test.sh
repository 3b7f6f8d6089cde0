#!/usr/bin/env bash
# No function in src/ is longer than LIMIT lines, except flat switch tables (a switch whose case
# labels are at least a quarter of the function's lines: one short arm per kind of term, which
# reads as a table and would only get harder to read split up). Lists the longest functions
# either way, so the log shows how close the code is to the limit. Needs Universal Ctags (for
# each function's end line); without it the test is skipped (exit 77).
# usage: function_length_test.sh SOURCE_DIR [LIMIT]
set -euo pipefail
root=$1
limit=${2:-60}
if ! ctags --version 2>/dev/null | grep -q 'Universal Ctags'; then
  echo "Universal Ctags not found: skipped (apt-get install universal-ctags)"
  exit 77
fi
cd "$root"
# name, file, first line, last line of every function definition
functions=$(ctags -R --languages=C++ --kinds-C++=f --fields=+ne -o - src |
  awk -F'\t' '{ ln = ""; en = "";
                for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) ln = substr($i, 6); if ($i ~ /^end:/) en = substr($i, 5) }
                if (ln != "" && en != "") print $1 "\t" $2 "\t" ln "\t" en }')
report=""
too_long=0
while IFS=$'\t' read -r name file first last; do
  lines=$((last - first + 1))
  labels=$(sed -n "${first},${last}p" "$file" | grep -cE '^\s*(case .*:|default:)' || true)
  kind=function
  [ $((labels * 4)) -ge "$lines" ] && kind="switch table"
  report+="$lines $file:$first $name ($kind)"$'\n'
  if [ "$lines" -gt "$limit" ] && [ "$kind" = function ]; then
    echo "$file:$first: error: $name is $lines lines (limit $limit): split it into named phases"
    too_long=$((too_long + 1))
  fi
done <<< "$functions"
echo "the longest functions:"
longest=$(sort -rn <<< "$report")  # (not piped into head: pipefail and SIGPIPE)
sed -n '1,12s/^/  /p' <<< "$longest"
count=$(grep -c . <<< "$functions")
echo "$count functions, $too_long over $limit lines"
[ "$too_long" -eq 0 ]
