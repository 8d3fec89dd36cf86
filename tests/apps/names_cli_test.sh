#!/usr/bin/env bash
# A misspelt name in a config or an option exits 2 with the field, the value and the known names
# (as `ilosa … --help` lists them), before anything runs: no output folder is made.
set -euo pipefail
ilosa="$1"
cd "$(dirname "$0")/../.."
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cli_program="$ilosa"
source tests/apps/cli_expect.sh  # the folder is the checkout now

# An experiment config with a misspelt update rule: refused before any run starts.
sed 's/^  update_rule: pseudo-inverse /  update_rule: pseudo-inversee /' \
  experiments/A-unplug.yaml >"$work/typo.yaml"
grep -q pseudo-inversee "$work/typo.yaml" || fail "the test could not plant the typo"
expect_error "learner.update_rule: must be one of" run "$work/typo.yaml" --quick \
  --out "$work/run"
[[ ! -e "$work/run" ]] || fail "a refused config left an output folder"
expect_error "learner.update_rule: must be one of" sweep "$work/typo.yaml" --out "$work/sweep"
[[ ! -e "$work/sweep" ]] || fail "a refused sweep left an output folder"

# The learner's own config file, and the command line's names.
printf 'stabilizer: varaince-gradient\n' >"$work/learner.yaml"
expect_error "stabilizer must be one of" train --demo data/reference-replay/demo.csv \
  --config "$work/learner.yaml" --out "$work/m.json"
expect_error "--preset: unknown learner preset 'referense'; known: " train \
  --demo data/reference-replay/demo.csv --preset referense --out "$work/m.json"
[[ ! -e "$work/m.json" ]] || fail "a refused train wrote a model"
expect_error "--task: unknown task 'unplugg'; known: " teach --task unplugg --port 0
# The ROS subcommands (built when ROS is found) refuse the name before contacting ROS.
if "$ilosa" --help | grep -q "sim-ros"; then
  expect_error "--task: unknown task 'unplugg'; known: " sim-ros --task unplugg
  expect_error "--task: unknown task 'unplugg'; known: " ros-node --task unplugg
fi
expect_error "--regressor: unknown regressor 'sparse'; known: " gp-train --data /nonexistent.csv \
  --inputs x --outputs y --regressor sparse
expect_error "--optimizer: unknown optimizer 'sgd'; known: " gp-train --data /nonexistent.csv \
  --inputs x --outputs y --optimizer sgd
expect_error "unknown kernel 'rfb'" gp-train --data /nonexistent.csv --inputs x --outputs y \
  --kernel 'const*rfb+white'
printf 'regressor: sparse-vfee\n' >"$work/lasa.yaml"
expect_error "regressor must be one of" lasa --data data/lasa/Angle.csv --out "$work/lasa" \
  --config "$work/lasa.yaml"
[[ ! -e "$work/lasa" ]] || fail "a refused LASA config left an output folder"

# The help texts list what the registries hold.
help=$("$ilosa" gp-train --help)
for name in exact sparse-vfe nlopt-lbfgs rbf wendland ilosa-nullspace; do
  [[ "$help" == *"$name"* ]] || fail "gp-train --help does not list '$name'"
done
echo "names at the edge: ok"
