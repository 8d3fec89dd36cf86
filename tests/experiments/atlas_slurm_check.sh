#!/usr/bin/env bash
# `ilosa sweep experiments/atlas.yaml --quick --slurm` on a real single-node Slurm cluster
# started here (slurm_cluster.sh: munged, slurmctld, slurmd on 127.0.0.1, free ports), then:
#  1. shard 1 made to fail on purpose (a file where its result directory must go, so its
#     `ilosa sweep` exits 2): its task still ends with 0, the afterok merge runs (Slurm cancels
#     the afternotok one) and its summary.json lists shard 1's runs as missing; the merge's log
#     names the failed shard;
#  2. `--resume` submits shard 1 alone; the merged summary then equals the local
#     `ilosa atlas --quick` one in LOCAL (same runs, same metrics but wall-clock times), and the
#     merge job wrote atlas.md and runs.csv;
#  3. a task killed while it runs (SIGKILL to its batch shell and children, as a node failure):
#     the afternotok merge runs instead (Slurm cancels the afterok one) and lists the missing
#     runs; `--resume` submits that shard alone, and the result equals LOCAL again.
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

job_state() {
  scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2
}
# Waits until merge job $1 has COMPLETED and merge job $2 was CANCELLED by Slurm (its
# dependency can no longer hold); fails if $1 fails or $2 runs instead.
wait_for_merges() {
  local runs="$1" cancelled="$2" a b i
  for i in $(seq 1 1200); do
    a=$(job_state "$runs"); b=$(job_state "$cancelled")
    case "$a" in
      FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) echo "merge job $runs ended $a"; return 1 ;;
    esac
    case "$b" in
      RUNNING|COMPLETED|FAILED) echo "merge job $cancelled ran ($b), expected $runs alone"; return 1 ;;
    esac
    if [ "$a" = COMPLETED ] && { [ "$b" = CANCELLED ] || [ -z "$b" ]; }; then return 0; fi
    sleep 0.5
  done
  echo "merge jobs $runs ($a) and $cancelled ($b) still not settled after 10 minutes"; return 1
}
submit() {
  "$ilosa" sweep experiments/atlas.yaml --quick --slurm --array-size 4 --out "$work/res" "$@" \
    >"$work/submit.out" 2>&1 || { cat "$work/submit.out"; exit 1; }
  cat "$work/submit.out"
  array_job=$(sed -n 's/^submitted array job \([0-9]*\) .*/\1/p' "$work/submit.out")
  merge_job=$(sed -n 's/.*merge job \([0-9]*\) (afterok:.*/\1/p' "$work/submit.out")
  fallback_job=$(sed -n 's/.*merge job \([0-9]*\) (afternotok:.*/\1/p' "$work/submit.out")
  test -n "$array_job" && test -n "$merge_job" && test -n "$fallback_job" ||
    { echo "no array, merge and fallback merge job ids printed"; exit 1; }
}
# summary.json is incomplete and lists exactly the runs missing from the merged directory.
check_missing() {
  python3 - "$work/res" <<'PY'
import json, os, sys
res = sys.argv[1]
s = json.load(open(os.path.join(res, "summary.json")))
planned = json.load(open(os.path.join(res, "experiment.json")))["runs"]
absent = [r for r in planned if not os.path.exists(os.path.join(res, r, "metrics.json"))]
assert not s["complete"] and s["runs_found"] < s["runs_expected"], s
assert absent and s["missing_runs"] == absent, (s["missing_runs"], absent)
print(f"missing in the merge's summary: {len(absent)} of {s['runs_expected']} runs")
PY
}

start=$(date +%s)
# 1. Shard 1 fails on purpose.
mkdir -p "$work/res/shards"
: >"$work/res/shards/1"
submit
wait_for_merges "$merge_job" "$fallback_job"
echo "slurm run with a failed shard: $(( $(date +%s) - start )) s wall"
test "$(job_state "${array_job}_1")" = COMPLETED || test -z "$(job_state "${array_job}_1")" ||
  { echo "task 1 ended $(job_state "${array_job}_1"), expected COMPLETED (exit 0)"; exit 1; }
grep -q '"exit_status": 2' "$work/res/slurm/outcomes/shard-1.json" ||
  { echo "shard 1's outcome: $(cat "$work/res/slurm/outcomes/shard-1.json")"; exit 1; }
grep -q '^failed shard: {"shard": 1,' "$work/res/slurm/logs/merge-$merge_job.out" ||
  { echo "the merge's log does not name shard 1"; cat "$work/res/slurm/logs/merge-$merge_job.out"; exit 1; }
check_missing
lost=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["missing_runs"]))' "$work/res/summary.json")
test "$lost" -eq 4 || { echo "expected shard 1's 4 runs missing, got $lost"; exit 1; }

# 2. Resumed: shard 1 alone, then the result equals the local one.
rm -f "$work/res/shards/1"
submit --resume
grep -q "missing shards 1$" "$work/submit.out" || { echo "--resume did not submit shard 1 alone"; exit 1; }
wait_for_merges "$merge_job" "$fallback_job"
for f in summary.json runs.csv atlas.md atlas.html slurm/array.sbatch slurm/merge.sbatch; do
  test -s "$work/res/$f" || { echo "no $f in the Slurm result"; exit 1; }
done
ls "$work/res/slurm/logs/" | grep -q '^shard-.*_3\.out$' || { echo "no log of array task 3"; exit 1; }
python3 "$here/compare_summaries.py" "$local_result/summary.json" "$work/res/summary.json"

# 3. A task killed while it runs: its results gone from shards/2 and from the merged directory,
#    resumed, and its batch shell killed once it runs.
lost=$(cd "$work/res/shards/2" && find . -name metrics.json | sed 's|^\./||; s|/metrics.json$||')
test -n "$lost" || { echo "shard 2 has no runs"; exit 1; }
for id in $lost; do rm -rf "${work:?}/res/$id"; done
rm -rf "$work/res/shards/2"
submit --resume
grep -q "missing shards 2$" "$work/submit.out" || { echo "--resume did not submit shard 2 alone"; exit 1; }
for i in $(seq 1 600); do
  state=$(job_state "${array_job}_2")
  [ "$state" = RUNNING ] && break
  [ -n "$state" ] && [ "$state" != PENDING ] && { echo "task 2 ended $state before it was killed"; exit 1; }
  sleep 0.1
done
scancel --full --signal=KILL "${array_job}_2"
wait_for_merges "$fallback_job" "$merge_job"
grep -q "a task of the array was killed" "$work/res/slurm/logs/merge-$fallback_job.out" ||
  { echo "the afternotok merge's log"; cat "$work/res/slurm/logs/merge-$fallback_job.out"; exit 1; }
check_missing
submit --resume
grep -q "missing shards 2$" "$work/submit.out" || { echo "--resume did not submit shard 2 alone"; exit 1; }
wait_for_merges "$merge_job" "$fallback_job"
python3 "$here/compare_summaries.py" "$local_result/summary.json" "$work/res/summary.json"
echo "slurm test: $(( $(date +%s) - start )) s wall"
echo "ok: failed and killed shards show as missing runs; resumed, the slurm result equals the local one"
