#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan + UBSan) and runs each for a
# bounded time, after replaying its regression inputs (fuzz/regressions/<target>: inputs that
# once failed, each must now pass). CI runs it with a short time per target (scripts/test.sh
# fuzz); run it longer by hand.
#
# Usage: scripts/fuzz.sh [--seconds S] [--jobs J] [--seed N] [TARGET …]
#   S  seconds per target (default 60); J targets at a time (default: the cores);
#   N  libFuzzer's random seed (default 1, so that a run mutates the same way each time and only
#      its length depends on the machine's speed; vary it for longer runs by hand);
#   TARGET  e.g. kernel_spec or kernel_spec_fuzzer (default: every target that was built).
# A crash, a leak, undefined behaviour, a time-out (10 s per input) or memory above 2 GB fails
# the run (exit 1); the input is left in build/fuzz/artifacts/ — add it to
# fuzz/regressions/<target>/ with the fix. The corpus each target grows is kept in
# build/fuzz/corpus/<target>/ and reused by the next run; the logs are in build/fuzz/logs/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=60
jobs="$(nproc)"
seed=1
targets=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("${1%_fuzzer}"); shift ;;
  esac
done
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -ge 1 ]] || { echo "fuzz.sh: --seconds '$seconds' is not a positive integer" >&2; exit 2; }
[[ "$jobs" =~ ^[0-9]+$ && "$jobs" -ge 1 ]] || { echo "fuzz.sh: --jobs '$jobs' is not a positive integer" >&2; exit 2; }
[[ "$seed" =~ ^[0-9]+$ && "$seed" -ge 1 ]] || { echo "fuzz.sh: --seed '$seed' is not a positive integer" >&2; exit 2; }

bash "$root/scripts/setup.sh"
cd "$root"
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
start=$SECONDS
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
echo "fuzz: built in $((SECONDS - start)) s"

bin="$root/build/fuzz/fuzz"
if ((${#targets[@]} == 0)); then
  for binary in "$bin"/*_fuzzer; do
    name="$(basename "$binary")"
    targets+=("${name%_fuzzer}")
  done
fi
for target in "${targets[@]}"; do
  [[ -x "$bin/${target}_fuzzer" ]] || { echo "fuzz.sh: no target '$target' in $bin" >&2; exit 2; }
done

# Inputs beyond the limit are not generated; the model files need more room than a spec.
max_len() {
  case "$1" in
    model_file|events) echo 16384 ;;
    *) echo 4096 ;;
  esac
}

logs="$root/build/fuzz/logs" artifacts="$root/build/fuzz/artifacts"
mkdir -p "$logs" "$artifacts"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# Runs one target (in the background); its verdict goes to logs/<target>.result.
fuzz_one() {
  local target="$1" binary="$bin/${1}_fuzzer" log="$logs/$1.log"
  local corpus="$root/build/fuzz/corpus/$target" seeds="$root/fuzz/corpus/$target"
  local regressions="$root/fuzz/regressions/$target"
  mkdir -p "$corpus"
  rm -f "$logs/$target.result"
  # The temporary files of the file readers' targets go to a folder of their own.
  local tmp; tmp="$(mktemp -d)"
  if [[ -d "$regressions" ]] && compgen -G "$regressions/*" >/dev/null; then
    if ! TMPDIR="$tmp" "$binary" -runs=1 "$regressions"/* >"$logs/$target.regressions.log" 2>&1; then
      echo "regression $regressions: an input that once failed fails again ($logs/$target.regressions.log)" \
        >"$logs/$target.result"
      rm -rf "$tmp"
      return
    fi
  fi
  local dirs=("$corpus")
  [[ -d "$seeds" ]] && dirs+=("$seeds")
  [[ -d "$regressions" ]] && dirs+=("$regressions")
  if TMPDIR="$tmp" "$binary" -max_total_time="$seconds" -max_len="$(max_len "$target")" \
      -seed="$seed" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/${target}-" "${dirs[@]}" >"$log" 2>&1; then
    local runs rate
    runs="$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')"
    rate="$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')"
    echo "ok $runs executions in $seconds s ($rate/s), corpus $(ls "$corpus" | wc -l) inputs" \
      >"$logs/$target.result"
  else
    echo "FAILED (input in $artifacts/, log $log)" >"$logs/$target.result"
  fi
  rm -rf "$tmp"
}

running=0
for target in "${targets[@]}"; do
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
  fuzz_one "$target" &
  running=$((running + 1))
done
wait

failed=0
for target in "${targets[@]}"; do
  result="$(cat "$logs/$target.result" 2>/dev/null || echo "FAILED (no result)")"
  echo "fuzz: $target: $result"
  if [[ "$result" != ok* ]]; then
    failed=1
    [[ -f "$logs/$target.log" ]] && grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$logs/$target.log" | head -20 >&2
  fi
done
echo "fuzz: ${#targets[@]} targets, $seconds s each, $jobs at a time; total $((SECONDS - start)) s"
exit "$failed"
