# Experiment B of the ILoSA paper: pushing a box to a goal; in the contact-loss variant the box
# is removed mid-push (the contact-loss variants teach on the full push and evaluate with the
# box taken away). Variable stiffness with a bounded attractor distance (ILoSA) vs an
# attractor-only policy (constant stiffness, unbounded attractor distance, and the controller's
# attractor-error clip raised to match). Paper: peak speed after contact loss with variable K and
# bounded Δx less than half that of attractor-only.
name: B-push-box
description: push a box, box removed mid-push; variable stiffness vs attractor-only
task:
  name: push-box
  parameters: {remove_box_at_s: -1}
teacher: {profile: expert, demonstrations: 1}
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
  # Taught on the full push, evaluated with the box taken away 3 s into the push.
  variable-stiffness-contact-loss:
    evaluation: {task_parameters: {remove_box_at_s: 3}}
  attractor-only-contact-loss:
    evaluation: {task_parameters: {remove_box_at_s: 3}}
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
  variants: {variable-stiffness: null}
