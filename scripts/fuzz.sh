#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan + UBSan) and runs each for a
# bounded time from its seed corpus (fuzz/corpus/<target>) and its regression inputs
# (fuzz/regressions/<target>: inputs that once crashed, replayed first).
# Usage: scripts/fuzz.sh [--seconds S] [TARGET …]      (default: 60 s, every target)
# A crash, a leak, a time-out (10 s per input) or memory above 2 GB fails the run; the input is
# left in build/fuzz/artifacts/ — add it to fuzz/regressions/<target>/ with the fix.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=60
targets=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if ((${#targets[@]} == 0)); then
  targets=(kernel_spec csv_table experiment_config learner_config lasa_config model_file events)
fi
bash "$root/scripts/setup.sh"
cd "$root"
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
work="$root/build/fuzz/work"
mkdir -p "$work" "$root/build/fuzz/artifacts"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for target in "${targets[@]}"; do
  binary="$root/build/fuzz/fuzz/${target}_fuzzer"
  corpus="$work/$target"
  rm -rf "$corpus"
  mkdir -p "$corpus"
  cp -r "$root/fuzz/corpus/$target/." "$corpus/"
  regressions="$root/fuzz/regressions/$target"
  if [[ -d "$regressions" ]] && compgen -G "$regressions/*" >/dev/null; then
    "$binary" -runs=0 "$regressions"/* >"$work/$target.regressions.log" 2>&1 ||
      { cat "$work/$target.regressions.log"; echo "fuzz: $target: a regression input fails" >&2; exit 1; }
  fi
  log="$work/$target.log"
  if ! "$binary" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$root/build/fuzz/artifacts/${target}-" \
      "$corpus" >"$log" 2>&1; then
    tail -60 "$log"
    echo "fuzz: $target FAILED (input in build/fuzz/artifacts/)" >&2
    exit 1
  fi
  runs="$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')"
  echo "fuzz: $target: $runs executions in $seconds s, no failure"
done
