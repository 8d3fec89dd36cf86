# Ablation on the unplugging task: kernels × update rules × stabilisers, with the exact GP (the
# regressor has its own ablation, ablation-unplug-regressors.yaml). One run per combination.
name: ablation-unplug-components
description: kernel x update rule x stabiliser on unplug
task:
  name: unplug
teacher: {profile: expert, demonstrations: 1}
learner:
  preset: default
  optimizer_restarts: 3
interaction: {max_correction_rounds: 2, duration_s: 10}
evaluation: {rollouts: 1, duration_s: 10}
seeds: [1]
sweep:
  learner.attractor_kernel:
    - ilosa
    - "const(value=0.01,bounds=[5e-4,0.04])*matern52(ard,length_scale=0.1,bounds=[0.025,0.2])+white(noise=2.5e-4,bounds=[1e-4,5e-4])"
  learner.update_rule: [pseudo-inverse, kernel-scaled, aggregate]
  learner.stabilizer: [variance-gradient, none]
quick:
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 6}
  evaluation: {duration_s: 6}
  sweep:
    learner.attractor_kernel: [ilosa]
    learner.update_rule: [pseudo-inverse]
    learner.stabilizer: [variance-gradient]
