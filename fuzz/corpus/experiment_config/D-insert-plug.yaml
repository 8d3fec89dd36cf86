# Experiment D of the ILoSA paper: inserting a plug into a socket with a 2 mm lateral tolerance,
# taught by 15 simulated non-expert users (tasks::sample_user, one per seed index). Paper:
# total teaching time 95.8 s, 2.07 rounds of correction, 100 % data efficiency.
name: D-insert-plug
description: insert a plug (2 mm tolerance), 15 simulated users
task:
  name: insert-plug
teacher: {profile: population, population_seed: 1, demonstrations: 1}
learner:
  preset: default
  # ℓ ≤ 0.1 m as in the authors' 2022 code (the reference ℓ ≤ 0.2 m is where every trained
  # kernel ends on these 25–30 cm paths; docs/experiments.md compares both)
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 3
interaction: {max_correction_rounds: 4, duration_s: 10}
evaluation: {rollouts: 1, duration_s: 10}
seeds: {first: 1, count: 15}
quick:
  seeds: {first: 1, count: 1}
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 7}
  evaluation: {duration_s: 7}
