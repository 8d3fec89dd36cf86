# Ablation on the unplugging task: the learner's regressor (config `regressor`, issue 8) with
# everything else fixed. sparse-vfe and sparse-fitc use M = 16 inducing inputs (subsampled along
# the demonstration), well below the demonstration's size, so they are real approximations.
# compact needs a compactly supported kernel: it runs with a Wendland kernel of the preset's
# prior and noise (support 0.3 m ≈ 3 RBF length scales of 0.1 m), and exact-wendland is the
# exact GP with that kernel, its reference (the same mean, a smaller variance); their null-space
# kernels are the Wendland form of ilosa-nullspace. The others use the paper configs' kernel
# (ilosa-2022, ℓ ≤ 0.1 m).
name: ablation-unplug-regressors
description: regressor (exact, sparse-vfe, sparse-fitc, compact) on unplug
task:
  name: unplug
teacher: {profile: expert, demonstrations: 1}
learner:
  preset: default
  attractor_kernel: ilosa-2022
  update_rule: pseudo-inverse
  optimizer_restarts: 3
  inducing: 16
interaction: {max_correction_rounds: 2, duration_s: 10}
evaluation: {rollouts: 1, duration_s: 10}
seeds: [1, 2, 3]
variants:
  exact: {learner: {regressor: exact}}
  sparse-vfe: {learner: {regressor: sparse-vfe}}
  sparse-fitc: {learner: {regressor: sparse-fitc}}
  compact:
    learner:
      regressor: compact
      attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*wendland(ard,length_scale=0.3,bounds=[0.075,0.6])+white(noise=0.00025,bounds=[0.0001,0.0005])"
      nullspace_kernel: "const(value=0.01,bounds=[0.0005,0.04])*wendland(ard,length_scale=0.15,bounds=[0.075,0.3])+white(noise=0.00025,bounds=[0.0001,0.0005])"
  exact-wendland:
    learner:
      regressor: exact
      attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*wendland(ard,length_scale=0.3,bounds=[0.075,0.6])+white(noise=0.00025,bounds=[0.0001,0.0005])"
      nullspace_kernel: "const(value=0.01,bounds=[0.0005,0.04])*wendland(ard,length_scale=0.15,bounds=[0.075,0.3])+white(noise=0.00025,bounds=[0.0001,0.0005])"
quick:
  seeds: [1]
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 6}
  evaluation: {duration_s: 6}
  variants: {exact-wendland: null, sparse-fitc: null, compact: null}
