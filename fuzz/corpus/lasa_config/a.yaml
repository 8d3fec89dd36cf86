kernel: "const*matern32(ard)+white"
restarts: 2
every: 10
seed: 3
