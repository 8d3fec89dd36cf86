# The learner of experiment A (experiments/A-unplug.yaml, its quick variant): the authors' 2022
# attractor kernel (length scale <= 0.1 m) and the paper's pseudo-inverse update rule (Eq. 4).
attractor_kernel: ilosa-2022
update_rule: pseudo-inverse
optimizer_restarts: 1
