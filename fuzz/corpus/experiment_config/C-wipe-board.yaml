# Experiment C of the ILoSA paper: wiping a board in a periodic motion of at least 5 loops,
# pressing normal to it (every cell of the target area must see >= 5 N during a loop); then the
# same with a shelf above the board's far side that limits the motion. Paper: consistency (max
# RMSE between loops) 0.3 cm, data efficiency 98.5 % (83.1 % when adapting to the obstacle).
name: C-wipe-board
description: periodic wiping (5 loops), consistency; obstacle adaptation
task:
  name: wipe-board
  parameters: {loops: 5, min_force_n: 5}
teacher: {profile: expert, demonstrations: 1}
learner:
  preset: default
  # ℓ ≤ 0.1 m as in the authors' 2022 code (the reference ℓ ≤ 0.2 m is where every trained
  # kernel ends on these 25–30 cm paths; docs/experiments.md compares both)
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 3
interaction: {max_correction_rounds: 2, duration_s: 26}
evaluation: {rollouts: 1, duration_s: 26}
# Ten seeds (the person's motor noise, the optimiser's starts): these closed loops are chaotic,
# and two seeds gave no rate to report.
seeds: {first: 1, count: 10}
variants:
  free: {}
  obstacle: {task: {parameters: {obstacle: 1}}}
quick:
  seeds: [1]
  task: {parameters: {loops: 2}}
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 12}
  evaluation: {duration_s: 12}
  variants: {obstacle: null}
