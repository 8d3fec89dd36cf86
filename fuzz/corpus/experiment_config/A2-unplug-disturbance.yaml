# Experiment A′ of the ILoSA paper: the unplugging task evaluated under random pushes of
# N(10, 5) N per axis every 0.2 s, with the stabilising prior (Eq. 6) on and off, five runs each.
# Paper: mean goal error 33.7 cm without the prior (3 of 5 runs diverged), 3.3 cm with it.
name: A2-unplug-disturbance
description: unplug under random disturbance, stabilising prior on vs off
task:
  name: unplug
  parameters: {release_force_n: 30}
teacher: {profile: expert, demonstrations: 1}
learner:
  preset: default
  # ℓ ≤ 0.1 m as in the authors' 2022 code (the reference ℓ ≤ 0.2 m is where every trained
  # kernel ends on these 25–30 cm paths; docs/experiments.md compares both)
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 5
interaction: {max_correction_rounds: 2, duration_s: 12}
evaluation:
  rollouts: 1
  duration_s: 12
  disturbance: {mean_n: 10, stddev_n: 5, period_s: 0.2, hold_s: 0.2, random_sign: true}
seeds: [1, 2, 3, 4, 5]
variants:
  prior-on: {learner: {stabilizer: variance-gradient}}
  prior-off: {learner: {stabilizer: none}}
quick:
  seeds: [1]
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 8}
  evaluation: {duration_s: 8}
