# The ablation atlas: every task × attractor kernel × update rule × stabiliser × regressor ×
# seed, with everything else as in the paper configs (one expert demonstration, the population
# of simulated users on insertion). `ilosa atlas` runs it and writes atlas.md / atlas.html and
# runs.csv (docs/experiments.md, "The ablation atlas"); `ilosa sweep experiments/atlas.yaml
# --slurm` runs it as a Slurm job array (docs/cluster.md).
#
# The kernels share the prior and noise of the paper configs' kernel (ilosa-2022) and its length
# scale bound ℓ ∈ [0.025, 0.1] m; the compactly supported Wendland kernel has a support radius
# of 0.3 m ≈ 3 RBF length scales (bounds [0.075, 0.3] m), and its level also gives the null-space
# GP the Wendland form of ilosa-nullspace, since the compact regressor serves both GPs.
# The sparse regressors use M = 16 inducing inputs, well below a demonstration's size.
name: atlas
description: task x kernel x update rule x stabiliser x regressor x seed
task:
  name: unplug
teacher: {profile: expert, demonstrations: 1}
learner:
  preset: default
  update_rule: pseudo-inverse
  optimizer_restarts: 2
  inducing: 16
interaction: {max_correction_rounds: 2, duration_s: 10}
evaluation: {rollouts: 1, duration_s: 10}
seeds: [1, 2, 3]
# The task is the variant (its own settings as in its paper config).
variants:
  unplug:
    task: {name: unplug, parameters: {release_force_n: 30}}
  push-box:
    task: {name: push-box, parameters: {remove_box_at_s: -1}}
  wipe-board:
    task: {name: wipe-board, parameters: {loops: 5, min_force_n: 5}}
    interaction: {duration_s: 26}
    evaluation: {duration_s: 26}
  insert-plug:
    task: {name: insert-plug}
    teacher: {profile: population, population_seed: 1}
    interaction: {max_correction_rounds: 4}
sweep:
  kernel:
    rbf-ard:
      learner: {attractor_kernel: ilosa-2022}
    matern32:
      learner:
        attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*matern32(ard,length_scale=0.1,bounds=[0.025,0.1])+white(noise=0.00025,bounds=[0.0001,0.0005])"
    matern52:
      learner:
        attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*matern52(ard,length_scale=0.1,bounds=[0.025,0.1])+white(noise=0.00025,bounds=[0.0001,0.0005])"
    rq:
      learner:
        attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*rq(ard,length_scale=0.1,bounds=[0.025,0.1],alpha=1,alpha_bounds=[0.1,10])+white(noise=0.00025,bounds=[0.0001,0.0005])"
    wendland:
      learner:
        attractor_kernel: "const(value=0.01,bounds=[0.0005,0.04])*wendland(ard,length_scale=0.3,bounds=[0.075,0.3])+white(noise=0.00025,bounds=[0.0001,0.0005])"
        nullspace_kernel: "const(value=0.01,bounds=[0.0005,0.04])*wendland(ard,length_scale=0.15,bounds=[0.075,0.3])+white(noise=0.00025,bounds=[0.0001,0.0005])"
  learner.update_rule: [pseudo-inverse, kernel-scaled, aggregate]
  learner.stabilizer: [variance-gradient, none]
  learner.regressor: [exact, sparse-vfe, sparse-fitc, compact]
skip:
  - reason: the compact regressor needs a compactly supported kernel (its sparse Cholesky
      factor exists only where the kernel is zero beyond a radius)
    when: {learner.regressor: compact}
    unless: {kernel: wendland}
  - reason: the compact Wendland kernel runs only with the regressor that uses its compact
      support, the compact one (the exact and sparse regressors with it are compared in
      experiments/ablation-unplug-regressors.yaml)
    when: {kernel: wendland}
    unless: {learner.regressor: compact}
atlas:
  # The metrics drawn as heat maps over every pair of factors, per task.
  heat_maps: [success_rate, goal_error_m]
# The CI slice: every task, two kernels (one compact), two update rules, the exact and the
# compact regressor (so: rbf-ard with exact, wendland with compact), one seed, short rounds.
quick:
  seeds: [1]
  learner: {optimizer_restarts: 1}
  interaction: {max_correction_rounds: 1, duration_s: 6}
  evaluation: {duration_s: 6}
  variants:
    insert-plug:
      interaction: {max_correction_rounds: 1}
    wipe-board:
      task: {parameters: {loops: 2}}
      interaction: {duration_s: 12}
      evaluation: {duration_s: 12}
  sweep:
    kernel: {matern32: null, matern52: null, rq: null}
    learner.update_rule: [pseudo-inverse, kernel-scaled]
    learner.stabilizer: [variance-gradient]
    learner.regressor: [exact, compact]
