# Ablation on plug insertion (experiment D, the same 15 simulated users): the upper bound of the
# attractor kernel's length scale, everything else as in D-insert-plug.yaml. Training puts ℓ on
# its upper bound (the targets sit at the noise floor), so with ℓ ≤ 0.1 m (ilosa-2022, the paper
# configs' kernel) a correction at the face or in the hole reaches along the whole 10 cm descent
# and the approach, against a 2 mm clearance. A diagnostic of why D fails, not a default: the
# paper configs keep the authors' kernel (docs/experiments.md).
name: ablation-insert-length-scale
description: attractor length-scale bound (0.1, 0.05, 0.03 m) on plug insertion, 15 users
task:
  name: insert-plug
teacher: {profile: population, population_seed: 1, demonstrations: 1}
learner:
  preset: default
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 3
interaction: {max_correction_rounds: 4, duration_s: 10}
evaluation: {rollouts: 1, duration_s: 10}
seeds: {first: 1, count: 15}
variants:
  l-max-0.10: {}
  l-max-0.05:
    learner:
      attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.05,bounds=[0.01,0.05])+white(noise=0.00025,bounds=[0.0001,0.0005])"
  l-max-0.03:
    learner:
      attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.03,bounds=[0.01,0.03])+white(noise=0.00025,bounds=[0.0001,0.0005])"
quick:
  seeds: {first: 1, count: 1}
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 7}
  evaluation: {duration_s: 7}
  variants: {l-max-0.05: null}
