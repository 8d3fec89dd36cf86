#!/usr/bin/env bash
# The main job, with its default configuration: installs what is missing, builds, then runs the
# most complete pipeline the project has today (the paper suite `ilosa paper` is not built yet):
#   1. GP hyper-parameter training on a LASA handwriting shape (positions → velocities);
#   2. ILoSA with the authors' reference settings: train on a kinesthetic demonstration, replay a
#      teacher's correction stream, and compare what is sent to the robot with what the authors'
#      public code sends;
#   3. the simulated Franka Panda tracking a moving attractor under the impedance controller.
# Results go to out/main/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" release
cd "$root"
ilosa=build/release/apps/ilosa
out=out/main
mkdir -p "$out"
start=$SECONDS

echo "== 1/3 GP training on LASA 'Angle' (every 10th sample, mm and mm/s, const*matern32(ard)+white, 20 restarts)"
"$ilosa" gp-train --data data/lasa/Angle.csv --inputs x,y --outputs vx,vy --every 10 \
  --kernel 'const(value=100,bounds=[1e-3,1e5])*matern32(ard,length_scale=10,bounds=[0.1,1000])+white(noise=1,bounds=[1e-4,1e3])' \
  --optimizer nlopt-lbfgs --restarts 20 --seed 0 | tee "$out/lasa-angle-gp.json"

echo "== 2/3 ILoSA, reference preset: train on data/reference-replay/demo.csv, replay events.csv"
"$ilosa" train --preset reference --demo data/reference-replay/demo.csv --out "$out/reference-model.json"
"$ilosa" replay --model "$out/reference-model.json" --events data/reference-replay/events.csv \
  --out "$out/reference-replay.csv"
python3 scripts/compare_replay.py "$out/reference-replay.csv" data/reference-replay/reference_out.csv

echo "== 3/3 Simulated Panda: 10 s tracking a 10 cm circle at K = 600 N/m"
"$ilosa" sim --seconds 10 --stiffness 600 --json | tee "$out/sim.json"

echo "main job done in $((SECONDS - start)) s; results in $out/"
