#!/usr/bin/env bash
# `ilosa atlas --quick` end to end into OUT (kept: the Slurm test compares its summary with this
# one): atlas.md and atlas.html exist, every task has its heat maps (PNG files, embedded in the
# HTML), main effects and best/worst tables; runs.csv has a header and one row per planned run.
set -euo pipefail
ilosa="$1"
source_dir="$2"
out="$3"
rm -rf "$out"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
cd "$source_dir"
start=$(date +%s)
"$ilosa" atlas --quick --out "$out" --jobs 2 >"$log" 2>&1 || {
  echo "ilosa atlas --quick failed"; tail -n 30 "$log"; exit 1; }
echo "ilosa atlas --quick: $(( $(date +%s) - start )) s wall"
md="$out/atlas.md"
test -s "$md" || { echo "no atlas.md"; exit 1; }
test -s "$out/atlas.html" || { echo "no atlas.html"; exit 1; }
for task in unplug push-box wipe-board insert-plug; do
  for heading in "## Task: $task" "### Main effects on success_rate ($task)" \
                 "### Main effects on goal_error_m ($task)" "### Best and worst combinations ($task)"; do
    grep -qF "$heading" "$md" || { echo "atlas.md lacks '$heading'"; exit 1; }
  done
  for metric in success_rate goal_error_m; do
    png="$out/figures/atlas-$task-$metric.png"
    signature=$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')
    test "$signature" = "89504e470d0a1a0a" || { echo "$png is not a PNG"; exit 1; }
  done
done
for reason in "8 combinations, because the compact regressor needs a compactly supported kernel" \
              "8 combinations, because the compact Wendland kernel runs only with the regressor"; do
  grep "^Skipped by the config's rules (not run): " "$md" | grep -qF "$reason" ||
    { echo "atlas.md does not state the skipped combinations: $reason"; exit 1; }
done
grep -q "^## Every combination and its run time" "$md" || { echo "no run-time table"; exit 1; }
embedded=$(grep -o 'data:image/png;base64,' "$out/atlas.html" | wc -l)
test "$embedded" -eq 8 || { echo "atlas.html embeds $embedded figures, expected 8"; exit 1; }
planned=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["runs"]))' "$out/experiment.json")
rows=$(( $(wc -l <"$out/runs.csv") - 1 ))
test "$rows" -eq "$planned" || { echo "runs.csv has $rows rows, $planned runs planned"; exit 1; }
head -n 1 "$out/runs.csv" | grep -q '^id,group,variant,kernel,learner.regressor,learner.stabilizer,learner.update_rule,seed,status,wall_s,error,' ||
  { echo "runs.csv header: $(head -n 1 "$out/runs.csv" | cut -c1-200)"; exit 1; }
echo "ok: $planned runs, $embedded heat maps"
