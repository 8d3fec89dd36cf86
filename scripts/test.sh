#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test with CTest.
# Usage: scripts/test.sh [release|asan|fuzz]
#   fuzz: the libFuzzer targets under ASan + UBSan for a bounded time each (scripts/fuzz.sh;
#   ILOSA_FUZZ_SECONDS per target, default 10, as CI runs them: the cold clang build of what the
#   targets link takes most of the fuzz part's 8 minutes on 2 cores, docs/fuzzing.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-release}"
if [[ "$preset" == fuzz ]]; then
  exec bash "$root/scripts/fuzz.sh" --seconds "${ILOSA_FUZZ_SECONDS:-10}"
fi
bash "$root/scripts/build.sh" "$preset"
cd "$root"
ctest --preset "$preset" -j "$(nproc)"
