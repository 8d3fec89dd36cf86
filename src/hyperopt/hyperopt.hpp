#pragma once
// The hyperopt library at a glance (docs/hyperopt.md):
//   Objective            f(x) and ∇f(x) to minimise               objective.hpp
//   Bounds               the box the parameters stay in           bounds.hpp
//   OptimizerOptions     stopping rules, L-BFGS memory            optimizer_options.hpp
//   Status               why a run stopped, with string names     status.hpp
//   OptimizationSummary  the result of one run                    optimization_summary.hpp
//   Optimizer            the backend interface                    optimizer.hpp
//   make_optimizer       backends by name                         registry.hpp
//   minimize_multistart  seeded restarts, optionally threaded      multistart.hpp
// Backends: nlopt_lbfgs.hpp, ceres_lbfgs.hpp; their building blocks: evaluation_tracker.hpp,
// logistic_box.hpp.
#include "hyperopt/bounds.hpp"
#include "hyperopt/multistart.hpp"
#include "hyperopt/objective.hpp"
#include "hyperopt/optimization_summary.hpp"
#include "hyperopt/optimizer.hpp"
#include "hyperopt/optimizer_options.hpp"
#include "hyperopt/registry.hpp"
#include "hyperopt/status.hpp"
