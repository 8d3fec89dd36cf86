#!/usr/bin/env bash
# `ilosa sweep experiments/atlas.yaml --quick --slurm` on a real single-node Slurm cluster
# started here (slurm_cluster.sh: munged, slurmctld, slurmd on 127.0.0.1, free ports), then:
#  1. the merged summary.json equals the local `ilosa atlas --quick` one in LOCAL (same runs,
#     same metrics but wall-clock times), and the merge job wrote atlas.md and runs.csv;
#  2. a lost shard (its results deleted, as after a failed array task) shows as missing runs in
#     the merge's summary, and `--resume` submits that shard alone; the result equals LOCAL again.
# Every daemon it started is stopped on exit, also on failure (trap).
set -euo pipefail
ilosa="$1"
source_dir="$2"
local_result="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/slurm_cluster.sh"
work="$(mktemp -d /tmp/ilosa_slurm_test.XXXXXX)"
cleanup() {
  local status=$?
  if [ "$status" -ne 0 ]; then
    echo "--- slurm logs" >&2
    tail -n 15 "$work"/cluster/log/*.log >&2 2>/dev/null || true
    tail -n 15 "$work"/res/slurm/logs/* >&2 2>/dev/null || true
  fi
  slurm_cluster_stop "$work/cluster"
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
if [ "$(id -u)" -ne 0 ]; then echo "skipped: slurmd must run as root"; exit 77; fi
test -s "$local_result/summary.json" || { echo "no local result in $local_result"; exit 1; }
for tool in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null || { echo "$tool is not installed (slurm-wlm, munge)"; exit 1; }
done
slurm_cluster_start "$work/cluster"
cd "$source_dir"

# Waits until job $1 has ended; fails unless it COMPLETED.
wait_for_job() {
  local job="$1" state="" i
  for i in $(seq 1 1200); do
    state=$(scontrol show job "$job" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2)
    case "$state" in
      COMPLETED) return 0 ;;
      FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) echo "job $job ended $state"; return 1 ;;
    esac
    if scontrol show job "$job" 2>/dev/null | grep -q 'Reason=DependencyNeverSatisfied'; then
      echo "job $job: its array failed (DependencyNeverSatisfied)"; return 1
    fi
    sleep 0.5
  done
  echo "job $job still $state after 10 minutes"; return 1
}
submit() {
  "$ilosa" sweep experiments/atlas.yaml --quick --slurm --array-size 4 --out "$work/res" "$@" \
    >"$work/submit.out" 2>&1 || { cat "$work/submit.out"; exit 1; }
  cat "$work/submit.out"
  merge_job=$(sed -n 's/.*merge job \([0-9]*\) (afterok:.*/\1/p' "$work/submit.out")
  test -n "$merge_job" || { echo "no merge job id printed"; exit 1; }
}

start=$(date +%s)
submit
wait_for_job "$merge_job"
echo "slurm run: $(( $(date +%s) - start )) s wall"
for f in summary.json runs.csv atlas.md atlas.html slurm/array.sbatch slurm/merge.sbatch; do
  test -s "$work/res/$f" || { echo "no $f in the Slurm result"; exit 1; }
done
ls "$work/res/slurm/logs/" | grep -q '^shard-.*_3\.out$' || { echo "no log of array task 3"; exit 1; }
python3 "$here/compare_summaries.py" "$local_result/summary.json" "$work/res/summary.json"

# A lost shard: its results gone from shards/1 and from the merged directory.
lost=$(cd "$work/res/shards/1" && find . -name metrics.json | sed 's|^\./||; s|/metrics.json$||')
test -n "$lost" || { echo "shard 1 has no runs"; exit 1; }
for id in $lost; do rm -rf "${work:?}/res/$id"; done
rm -rf "$work/res/shards/1"
"$ilosa" merge "$work"/res/shards/* --out "$work/res" >/dev/null
python3 - "$work/res/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert not s["complete"] and s["runs_found"] < s["runs_expected"], s
print(f"after a lost shard: {s['runs_found']} of {s['runs_expected']} runs, complete: false")
PY
submit --resume
grep -q "missing shards 1$" "$work/submit.out" || { echo "--resume did not submit shard 1 alone"; exit 1; }
wait_for_job "$merge_job"
python3 "$here/compare_summaries.py" "$local_result/summary.json" "$work/res/summary.json"
echo "ok: slurm result equals the local one, before and after a resumed shard"
