regressor: sparse-vfe
inducing: 64
inducing_selection: greedy-variance
