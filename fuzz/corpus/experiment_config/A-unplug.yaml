# Experiment A of the ILoSA paper: unplugging a plug held in a socket by a detent (30 N
# release force, the force discontinuity and recoil), then carrying it to a goal within 3 cm;
# one vs three kinesthetic demonstrations. Paper (real robot): demo 6.7 s / 23.8 s, feedback
# 1.96 s / 1.61 s, data efficiency 95.4 % / 96.1 %, goal error 0.9 cm / 1.4 cm.
name: A-unplug
description: unplug and carry to a goal, 1 vs 3 demonstrations (the paper's update rule)
task:
  name: unplug
  parameters: {release_force_n: 30}
teacher: {profile: expert}
learner:
  preset: default
  # ℓ ≤ 0.1 m as in the authors' 2022 code (the reference ℓ ≤ 0.2 m is where every trained
  # kernel ends on these 25–30 cm paths; docs/experiments.md compares both)
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse        # the paper's Eq. 4
  optimizer_restarts: 5
interaction: {max_correction_rounds: 3, duration_s: 12}
evaluation: {rollouts: 1, duration_s: 12}
seeds: [1, 2, 3]
variants:
  one-demo: {teacher: {demonstrations: 1}}
  three-demos: {teacher: {demonstrations: 3}}
quick:
  seeds: [1]
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 8}
  evaluation: {duration_s: 8}
  variants: {three-demos: null}
