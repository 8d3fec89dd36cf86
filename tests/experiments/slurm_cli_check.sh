#!/usr/bin/env bash
# The command-line contract of `ilosa sweep --slurm` and `ilosa atlas` without a cluster: a dry
# run writes DIR/slurm/ and prints the sbatch commands; bad options exit 2 naming the option and
# the value; without sbatch on PATH a real submission fails (exit 1) saying so.
set -uo pipefail
ilosa="$1"
source_dir="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cd "$source_dir"
fail() { echo "FAIL: $*"; exit 1; }
expect_exit() {  # expect_exit CODE NEEDLE ARGS...
  local code="$1" needle="$2"; shift 2
  "$ilosa" "$@" >"$out/stdout" 2>"$out/stderr"
  local got=$?
  [ "$got" -eq "$code" ] || fail "'$*' exited $got, expected $code: $(cat "$out/stderr")"
  grep -qF -- "$needle" "$out/stdout" "$out/stderr" || fail "'$*' does not say '$needle': $(cat "$out/stderr")"
}
expect_exit 0 "dry run: wrote" sweep experiments/atlas.yaml --quick --slurm --dry-run \
  --partition batch --time 00:20:00 --array-size 6 --out "$out/res"
for f in array.sbatch merge.sbatch config.yaml submission.json; do
  test -s "$out/res/slurm/$f" || fail "dry run did not write slurm/$f"
done
grep -q '^#SBATCH --array=0-5$' "$out/res/slurm/array.sbatch" || fail "array.sbatch: $(cat "$out/res/slurm/array.sbatch")"
grep -q 'sbatch --parsable --kill-on-invalid-dep=yes --dependency=afterok:<array job id> .* afterok$' "$out/stdout" ||
  fail "no afterok merge printed"
grep -q 'sbatch --parsable --kill-on-invalid-dep=yes --dependency=afternotok:<array job id> .* afternotok$' "$out/stdout" ||
  fail "no afternotok merge printed"
test ! -e "$out/res/summary.json" || fail "a dry run ran something"
expect_exit 2 "--time: must be HH:MM:SS" sweep experiments/atlas.yaml --slurm --dry-run --time 1h --out "$out/t"
expect_exit 2 "--partition: must be a partition name" sweep experiments/atlas.yaml --slurm --dry-run --partition 'a b' --out "$out/p"
expect_exit 2 "need --slurm" sweep experiments/atlas.yaml --dry-run --out "$out/n"
expect_exit 2 "--shard" sweep experiments/atlas.yaml --slurm --shard 1/2 --out "$out/s"
expect_exit 2 "--resume" sweep experiments/atlas.yaml --slurm --resume --out "$out/none"
expect_exit 2 "--report-only" atlas --report-only --out "$out/empty"
env PATH=/nonexistent "$ilosa" sweep experiments/atlas.yaml --quick --slurm --out "$out/nosbatch" \
  >"$out/stdout" 2>"$out/stderr"
got=$?
[ "$got" -eq 1 ] || fail "without sbatch: exit $got, expected 1"
grep -q "is Slurm's sbatch on PATH" "$out/stderr" || fail "without sbatch: $(cat "$out/stderr")"
echo "ok"
