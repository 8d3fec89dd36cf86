#!/usr/bin/env bash
# A run's numbers do not depend on the machine's core count: the same quick wiping run with
# OpenBLAS started on one and on two threads writes the same time series and metrics, byte for
# byte (before runs pinned BLAS to one thread, the two differed from the 148th sample on).
# Usage: blas_threads_check.sh ILOSA_EXE SOURCE_DIR
set -euo pipefail
exe="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for n in 1 2; do
  OPENBLAS_NUM_THREADS=$n "$exe" run "$src/experiments/C-wipe-board.yaml" --quick --seed 1 \
    --out "$work/threads-$n" >"$work/log-$n.txt" 2>&1 || { cat "$work/log-$n.txt"; exit 1; }
done
status=0
for f in timeseries.csv model.json; do
  if ! cmp "$work/threads-1/free/seed-1/$f" "$work/threads-2/free/seed-1/$f"; then
    echo "FAIL: $f differs between 1 and 2 BLAS threads"
    status=1
  fi
done
# metrics.json without its wall-clock times
strip() { grep -v -E '"(wall_s|training_s|feedback_time_s)"' "$1"; }
if ! diff <(strip "$work/threads-1/free/seed-1/metrics.json") \
          <(strip "$work/threads-2/free/seed-1/metrics.json"); then
  echo "FAIL: metrics.json differs between 1 and 2 BLAS threads"
  status=1
fi
[ $status -eq 0 ] && echo "the same run on 1 and 2 BLAS threads: identical"
exit $status
