attractor_kernel: "const*matern32(ard)+white"
resampling_step: 3
goal_labelling: false
