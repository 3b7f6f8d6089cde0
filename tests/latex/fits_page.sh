#!/usr/bin/env bash
# No generated line is wider than the text block: the bundled corpus (without its deliberately
# wrong twins) as a standalone article or Beamer document compiles with no overfull \hbox, and
# no word of the PDF reaches into the right margin. The second check is needed because amsmath
# lets a too-wide align* row stick out without any warning in the log.
#   fits_page.sh DERIVCHECK DERIVATIONS_DIR article|beamer
set -euo pipefail
derivcheck=$1
corpus=$2
kind=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
flags=(--standalone --exclude-expected-refuted)
margin_pt=56.9   # article: a4, 2 cm margins
if [ "$kind" = beamer ]; then flags+=(--beamer); margin_pt=28.45; fi   # a frame: 1 cm
code=0
"$derivcheck" latex "$corpus" "${flags[@]}" -o "$tmp/doc.tex" >"$tmp/derivcheck.out" 2>&1 || code=$?
[ "$code" -le 1 ] || { cat "$tmp/derivcheck.out" >&2; echo "FAIL: derivcheck latex exited $code" >&2; exit 1; }
(cd "$tmp" && pdflatex -no-shell-escape -interaction=nonstopmode -halt-on-error doc.tex >pdflatex.stdout 2>&1) || {
  grep -A8 '^!' "$tmp/doc.log" >&2 || tail -40 "$tmp/pdflatex.stdout" >&2
  exit 1
}
fail=0
if grep -q '^Overfull \\hbox' "$tmp/doc.log"; then
  echo "FAIL: overfull boxes in the $kind document:" >&2
  grep -A2 '^Overfull \\hbox' "$tmp/doc.log" >&2
  fail=1
fi
pdftotext -bbox "$tmp/doc.pdf" "$tmp/words.html"
title_margin_pt=$margin_pt
[ "$kind" = beamer ] && title_margin_pt=8.5   # Beamer sets frame titles 0.3 cm from the edge
python3 - "$tmp/words.html" "$margin_pt" "$title_margin_pt" <<'PY' || fail=1
import re, sys
text = open(sys.argv[1], encoding="utf-8", errors="replace").read()
margin, title_margin = float(sys.argv[2]), float(sys.argv[3])
bad = []
for n, (width, body) in enumerate(re.findall(r'<page width="([\d.]+)"[^>]*>(.*?)</page>', text, re.S), 1):
    for ymin, xmax, word in re.findall(r'<word xMin="[\d.]+" yMin="([\d.]+)" xMax="([\d.]+)" yMax="[\d.]+">(.*?)</word>', body):
        in_title_bar = title_margin != margin and float(ymin) < 40
        limit = float(width) - (title_margin if in_title_bar else margin) + 2.0  # 2 pt for glyph overhang
        if float(xmax) > limit:
            bad.append(f"page {n}: '{word}' ends at {float(xmax):.1f}pt, the text block at {limit - 2:.1f}pt")
for b in bad[:20]:
    print("FAIL:", b, file=sys.stderr)
sys.exit(1 if bad else 0)
PY
[ "$fail" -eq 0 ] || exit 1
echo "ok: the $kind document of $corpus fits its text block ($(pdfinfo "$tmp/doc.pdf" | awk '/^Pages/ {print $2}') pages)"
