#!/usr/bin/env bash
# The worked subcommand of docs/extending.md (examples/extending/command_kernel_info.cpp) in a
# program built from the `ilosa` main and command registry: it is listed by --help, its help
# lists the registry's names, it prints what a spec parses to, and a misspelt name exits 2 with
# the option and the known names.
set -euo pipefail
program="$1"
cli_program="$program"
source "$(dirname "${BASH_SOURCE[0]}")/cli_expect.sh"

"$program" --help | grep -q "kernel-info" || fail "--help does not list kernel-info"

expect_error "--regressor: unknown regressor 'sparse'; known: " kernel-info --regressor sparse
regressors="${err##*known: }"
expect_error "unknown kernel 'rfb'" kernel-info --kernel "const*rfb"
kernels="${err#*known kernels: }"
kernels="${kernels%%;*}"
expect_error "--dimension: must be in [1, 64], got 0" kernel-info --dimension 0

# The help lists what the registries hold (the names came from the error messages above).
help=$("$program" kernel-info --help | tr -s ' \n' ' ')
[[ "$help" == *"one of $regressors"* ]] || fail "kernel-info --help lacks 'one of $regressors'"
IFS=', ' read -r -a kernel_names <<<"$kernels"
(( ${#kernel_names[@]} >= 5 )) || fail "too few kernel names parsed from '$kernels'"
for name in "${kernel_names[@]}"; do
  [[ "$help" == *"$name"* ]] || fail "kernel-info --help lacks the registered kernel $name"
done

out=$("$program" kernel-info --kernel "const*rbf(ard)+white" --dimension 3)
[[ "$out" == *"rbf.length_scale[2]"* ]] || fail "no third length scale in: $out"
[[ "$out" == *"fused exact-GP objective: yes"* ]] || fail "const*rbf(ard)+white not fused: $out"
out=$("$program" kernel-info --kernel "const*rq+white" --regressor compact)
[[ "$out" == *"fused exact-GP objective: no"* ]] || fail "rq has a shape parameter: $out"
out=$("$program" kernel-info --kernel "wendland" --regressor sparse-vfe)
[[ "$out" == *"support: compact"* ]] || fail "wendland is compactly supported: $out"
[[ "$out" == *"regressor sparse-vfe: inducing inputs"* ]] || fail "sparse-vfe: $out"

echo "ok"
