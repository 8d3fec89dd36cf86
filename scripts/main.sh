#!/usr/bin/env bash
# The main job, with its default configuration: installs what is missing, builds, then runs the
# paper suite in simulation (`ilosa paper`): the experiments A, A′, B, C and D of the ILoSA paper
# with their default configs (experiments/*.yaml), the paper's figures regenerated from the runs,
# and the report out/paper/report.md (+ a self-contained report.html) with this run's numbers
# beside the paper's. Extra arguments go to `ilosa paper` (e.g. --quick, --out DIR).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" release
cd "$root"
exec build/release/apps/ilosa paper "$@"
