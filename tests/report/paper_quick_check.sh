#!/usr/bin/env bash
# `ilosa paper --quick` end to end: the report exists in both forms, has the five tables, the two
# length-scale ablations, the findings, the versions and the run time, and every figure it links
# is a PNG on disk (and is embedded in the HTML).
set -euo pipefail
ilosa="$1"
source_dir="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cd "$source_dir"
"$ilosa" paper --quick --out "$out/paper" --jobs 2 >"$out/stdout" 2>"$out/stderr" || {
  echo "ilosa paper --quick failed"; tail -n 30 "$out/stderr"; exit 1; }
md="$out/paper/report.md"
html="$out/paper/report.html"
test -s "$md" || { echo "no report.md"; exit 1; }
test -s "$html" || { echo "no report.html"; exit 1; }
for heading in "Findings of the paper" "Table I:" "Table II:" "Table III:" "Table IV:" \
               "Table V:" "Ablation: the kernel's length-scale bound on wiping" \
               "Ablation: the kernel's length-scale bound on insertion" "Figures" \
               "Configurations and seeds" "Library versions" "Run time"; do
  grep -q "$heading" "$md" || { echo "report.md lacks '$heading'"; exit 1; }
done
# Tables carry numbers of this run: the goal error row of Table I has a mean ± sd.
grep -Eq '^\| one-demo \| goal error \[cm\] \| [0-9.e+-]+ ± [0-9.e+-]+ \|' "$md" ||
  { echo "Table I has no measured goal error"; exit 1; }
links=$(grep -o '](figures/[^)]*\.png)' "$md" | sed 's/^](//; s/)$//')
test -n "$links" || { echo "report.md links no figure"; exit 1; }
for link in $links; do
  signature=$(head -c 8 "$out/paper/$link" | od -An -tx1 | tr -d ' \n')
  test "$signature" = "89504e470d0a1a0a" || { echo "figure $link is not a PNG"; exit 1; }
done
count_md=$(echo "$links" | wc -l)
count_html=$(grep -o 'data:image/png;base64,' "$html" | wc -l)
test "$count_md" -eq "$count_html" ||
  { echo "report.html embeds $count_html figures, report.md links $count_md"; exit 1; }
grep -q "\[paper\] experiment" "$out/stderr" || { echo "no progress shown"; exit 1; }
echo "ok: $count_md figures, $(grep -c '^|' "$md") table rows"
