# Experiment B of the ILoSA paper: pushing a box to a goal; in the contact-loss variants the box
# is removed mid-push (they teach on the full push and evaluate with the box taken away once it
# has travelled half of the push, while robot and box move). Variable stiffness with a bounded
# attractor distance (ILoSA) vs an attractor-only policy (constant stiffness, unbounded attractor
# distance, and the controller's attractor-error clip raised to match). The attractor-only
# baseline must first be a working policy: its full-push variant, taught by the same teacher with
# up to 8 correction rounds, must reach the goal in at least 2 of 3 seeds, else the report says
# the comparison is not measurable. Paper: peak speed after contact loss with variable K and
# bounded Δx less than half that of attractor-only.
name: B-push-box
description: push a box, box removed mid-push; variable stiffness vs attractor-only
task:
  name: push-box
  parameters: {}
teacher: {profile: expert, demonstrations: 1}
# The most faithful plant: the arm's measured joint friction (Gaz et al.) and the Panda's
# reflexes (the default) on.
robot: {joint_friction: true, reflexes: franka}
learner:
  preset: default
  # ℓ ≤ 0.1 m as in the authors' 2022 code (the reference ℓ ≤ 0.2 m is where every trained
  # kernel ends on these 25–30 cm paths; docs/experiments.md compares both)
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 5
interaction: {max_correction_rounds: 3, duration_s: 10}
evaluation: {rollouts: 1, duration_s: 10}
seeds: [1, 2, 3]
variants:
  # The teaching and evaluation of the full push: goal error, data efficiency.
  variable-stiffness: {}
  # Taught on the full push (the same teaching as variable-stiffness), evaluated with the box
  # taken away half way through the push.
  variable-stiffness-contact-loss:
    evaluation: {task_parameters: {remove_box_at_progress: 0.5}}
  # The baseline on the full push: is it a working policy?
  attractor-only:
    interaction: {max_correction_rounds: 8}
    learner:
      max_stiffness_increment_n_per_m: 0
      max_stiffness_target_n_per_m: 0
      attractor_distance_limit_m: 0.5
    robot: {max_position_error_m: 0.5}
  attractor-only-contact-loss:
    interaction: {max_correction_rounds: 8}
    evaluation: {task_parameters: {remove_box_at_progress: 0.5}}
    learner:
      max_stiffness_increment_n_per_m: 0
      max_stiffness_target_n_per_m: 0
      attractor_distance_limit_m: 0.5
    robot: {max_position_error_m: 0.5}
quick:
  seeds: [1]
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 7}
  evaluation: {duration_s: 7}
  variants: {variable-stiffness: null, attractor-only: null}
