update_rule: pseudo-inverse
max_stabilizing_force_n: 15
