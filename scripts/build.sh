#!/usr/bin/env bash
# Installs what is missing, then configures and builds one CMake preset (default: release).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-release}"
bash "$root/scripts/setup.sh"
cd "$root"
# Paths relative to the checkout in ccache's keys, so that another clone (CI's) reuses the cache.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
