# Ablation on wiping (experiment C's free variant): the upper bound of the attractor kernel's
# length scale, everything else as in C-wipe-board.yaml. The demonstration's ~1 cm targets sit
# at the noise floor (σn = 1 cm), so training puts ℓ on its upper bound; with ℓ ≤ 0.1 m
# (ilosa-2022, the paper configs' kernel) the whole 9 × 3.6 cm loop lies within one length scale
# and every correction (Eq. 4) changes the field around the whole loop. Bounds of 5 and 3 cm let
# a correction stay on its part of the loop. A diagnostic of why C fails, not a default: the
# paper configs keep the authors' kernel (docs/experiments.md).
name: ablation-wipe-length-scale
description: attractor length-scale bound (0.1, 0.05, 0.03 m) on wiping
task:
  name: wipe-board
  parameters: {loops: 5, min_force_n: 5}
teacher: {profile: expert, demonstrations: 1}
learner:
  preset: default
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 3
interaction: {max_correction_rounds: 2, duration_s: 26}
evaluation: {rollouts: 1, duration_s: 26}
seeds: {first: 1, count: 10}
variants:
  l-max-0.10: {}
  l-max-0.05:
    learner:
      attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.05,bounds=[0.01,0.05])+white(noise=0.00025,bounds=[0.0001,0.0005])"
  l-max-0.03:
    learner:
      attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.03,bounds=[0.01,0.03])+white(noise=0.00025,bounds=[0.0001,0.0005])"
quick:
  seeds: [1]
  task: {parameters: {loops: 2}}
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 12}
  evaluation: {duration_s: 12}
  variants: {l-max-0.05: null}
