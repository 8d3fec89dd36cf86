#pragma once
// Seeded multi-start: minimise from x0 and from random points in the box, keep the best.
//
// Determinism (docs/hyperopt.md, "Multi-start"): all start points are drawn up front from one
// std::mt19937_64 seeded with `seed`, mapped to [lower, upper] with 53-bit uniform doubles
// (not std::uniform_real_distribution, whose output differs between standard libraries); each
// start gets a fresh Objective from the factory; the best is chosen by value with ties broken by
// start index. So the result is the same bit for bit for every thread count.
//
// The caller passes log-parameters, so uniform in x is log-uniform in the hyper-parameters.
//
// Usage:
//   auto optimizer = make_optimizer("nlopt-lbfgs");
//   MultiStartSummary m = minimize_multistart([&] { return std::make_unique<Nll>(data); },
//                                             *optimizer, bounds, x0, {20, seed, 2});
//   if (m.best.usable()) use(m.best.x);
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "hyperopt/bounds.hpp"
#include "hyperopt/objective.hpp"
#include "hyperopt/optimization_summary.hpp"
#include "hyperopt/optimizer.hpp"

namespace ilosa::hyperopt {

struct MultiStartOptions {
  /// Random starts in addition to x0 (0: only x0). Each costs up to max_evaluations calls.
  int restarts = 20;
  /// Seed of the generator that draws the random starts; same seed, same starts.
  std::uint64_t seed = 0;
  /// Threads that run starts concurrently (1: all in the caller's thread). The result does not
  /// depend on it. More threads than starts are not started. Must be in [1, 256].
  int threads = 1;

  /// Throws InvalidInput naming the field and the value.
  void validate() const;
};

struct MultiStartSummary {
  /// The chosen start's summary: the lowest value among usable starts (earliest index on
  /// ties); if no start is usable, the lowest value among all (best.usable() is then false).
  OptimizationSummary best;
  /// Index of the chosen start in `starts`.
  int best_start = 0;
  /// One summary per start, in start order: index 0 is x0, 1..restarts the random starts.
  std::vector<OptimizationSummary> starts;
  /// Sum of evaluations over all starts, as the optimisers requested them (deterministic).
  int total_evaluations = 0;
  /// Of those, answered from the shared cache of bit-identical points (shared_evaluation_cache.hpp)
  /// instead of evaluating again; depends on thread timing, so informational only.
  int cache_hits = 0;
  /// Wall-clock time of the whole multi-start.
  double seconds = 0;
};

/// The start points: column 0 is x0, columns 1..restarts are uniform in the box, drawn from
/// std::mt19937_64(seed). Throws InvalidInput for invalid bounds or x0.
Eigen::MatrixXd multistart_points(const Bounds& bounds, const Eigen::VectorXd& x0, int restarts,
                                  std::uint64_t seed);

/// Runs `optimizer` from every start point (see the file comment). `make_objective` is called
/// once per start, possibly from several threads at once; a null result is an InvalidInput
/// error. If a start throws, the remaining unstarted starts are skipped and the exception of the
/// lowest-index start that threw is rethrown after all threads have joined.
MultiStartSummary minimize_multistart(
    const std::function<std::unique_ptr<Objective>()>& make_objective, const Optimizer& optimizer,
    const Bounds& bounds, const Eigen::VectorXd& x0, const MultiStartOptions& options);

}  // namespace ilosa::hyperopt
