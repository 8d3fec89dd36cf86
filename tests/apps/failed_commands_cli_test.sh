#!/usr/bin/env bash
# Failed commands leave nothing half-made: run, sweep, merge, paper and lasa refused early (a bad
# config, an output that cannot be created, a missing or bad input) exit 2 naming what was
# wrong, and create no output folder, empty or half-filled.
set -euo pipefail
ilosa="$1"
cd "$(dirname "$0")/../.."
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cli_program="$ilosa"
source tests/apps/cli_expect.sh  # the folder is the checkout now

# refused PATTERN OUT ARGS…: exit code 2, PATTERN on stderr, and OUT does not exist afterwards.
refused() {
  local pattern="$1" out="$2"; shift 2
  expect_error "$pattern" "$@"
  [[ ! -e "$out" ]] || fail "ilosa $*: left '$out' behind ($(find "$out" | head -5 | tr '\n' ' '))"
}

touch "$work/file"
printf 'name: bad\ntask: {name: unplug}\nseeds: [1]\nbogus: 1\n' >"$work/bad.yaml"
config=experiments/A-unplug.yaml

# run and sweep
refused "bogus" "$work/o1" run "$work/bad.yaml" --out "$work/o1"
refused "--jobs" "$work/o2" run "$config" --quick --jobs 0 --out "$work/o2"
refused "cannot use '$work/file/o3'" "$work/file/o3" run "$config" --quick --out "$work/file/o3"
refused "bogus" "$work/o4" sweep "$work/bad.yaml" --out "$work/o4"
refused "--shard" "$work/o5" sweep "$config" --quick --shard 3/2 --out "$work/o5"
refused "--jobs" "$work/o6" sweep "$config" --quick --jobs 1000 --out "$work/o6"

# merge: an input that is not a result directory, then two shards that disagree on a run
mkdir -p "$work/not-results"
refused "has no experiment.json" "$work/m1" merge "$work/not-results" --out "$work/m1"
mkdir -p "$work/a/g/seed-1" "$work/a/g/seed-2" "$work/b/g/seed-2"
manifest='{"format":"ilosa-experiment","version":1,"name":"x","quick":false,"document":{"name":"x"},"runs":[]}'
run_record() {  # run_record DIR SEED GOAL_ERROR
  printf '{"format":"ilosa-run","version":1,"id":"g/seed-%s","group":"g","variant":"g","sweep_point":{},"seed":%s,"status":"ok","wall_s":1,"config":{},"metrics":{"goal_error_m":%s}}\n' \
    "$2" "$2" "$3" >"$1/g/seed-$2/metrics.json"
}
for d in a b; do echo "$manifest" >"$work/$d/experiment.json"; done
run_record "$work/a" 1 0.1
run_record "$work/a" 2 0.2
run_record "$work/b" 2 0.9
refused "different results" "$work/m2" merge "$work/a" "$work/b" --out "$work/m2"

# paper: a missing experiments folder, a bad job count
refused "has no A-unplug.yaml" "$work/p1" paper --quick --experiments "$work/none" --out "$work/p1"
refused "jobs" "$work/p2" paper --quick --jobs 0 --out "$work/p2"

# lasa: a bad config, a missing shape, a folder with one bad shape, an --out under a file
printf 'convergence_grid: 100000\n' >"$work/lasa.yaml"
refused "convergence_grid" "$work/l1" lasa --data data/lasa/Angle.csv --config "$work/lasa.yaml" \
  --out "$work/l1"
refused "$work/missing.csv" "$work/l2" lasa --data "$work/missing.csv" --out "$work/l2"
mkdir -p "$work/shapes"
cp data/lasa/Angle.csv "$work/shapes/Angle.csv"
printf 'demo,t,x,y,vx,vy\n0,0,1,2,3\n' >"$work/shapes/Broken.csv"
refused "Broken.csv" "$work/l3" lasa --all "$work/shapes" --out "$work/l3"
refused "is a file, not a folder" "$work/file/l4" lasa --data data/lasa/Angle.csv \
  --out "$work/file/l4"
# /proc takes no new folder (also for root, whom access() lets write anywhere): refused before
# the shape is learned.
refused "cannot create a folder in '/proc'" /proc/ilosa-no/l5 lasa --data data/lasa/Angle.csv \
  --out /proc/ilosa-no/l5
echo "failed commands: every refusal exits 2 and leaves no output folder"
