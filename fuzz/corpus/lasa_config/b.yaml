regressor: sparse-vfe
inducing: 32
stabilizer: variance-gradient
