#include "hyperopt/multistart.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <random>
#include <thread>

#include "common/errors.hpp"
#include "hyperopt/bound_corner_probe.hpp"
#include "hyperopt/shared_evaluation_cache.hpp"

namespace ilosa::hyperopt {
namespace {

// A uniform double in [0, 1) from the top 53 bits of one draw: the same numbers on every
// platform, since std::mt19937_64's output sequence is fixed by the standard.
double unit_uniform(std::mt19937_64& generator) {
  static const double kScale = std::ldexp(1.0, -53);
  return static_cast<double>(generator() >> 11) * kScale;
}

// Joins the worker threads however the caller's scope is left.
class ThreadGroup {
 public:
  ThreadGroup() = default;
  ThreadGroup(const ThreadGroup&) = delete;
  ThreadGroup& operator=(const ThreadGroup&) = delete;
  ~ThreadGroup() { join(); }
  template <typename Work>
  void start(Work work) {
    threads_.emplace_back(work);
  }
  void join() {
    for (auto& t : threads_) {
      if (t.joinable()) t.join();
    }
  }

 private:
  std::vector<std::thread> threads_;
};

// Index of the lowest value among usable starts, else among all; ties go to the earlier start.
int choose_best(const std::vector<OptimizationSummary>& starts) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(starts.size()); ++i) {
    if (starts[i].usable() && (best < 0 || starts[i].value < starts[best].value)) best = i;
  }
  if (best >= 0) return best;
  best = 0;
  for (int i = 1; i < static_cast<int>(starts.size()); ++i) {
    if (starts[i].value < starts[best].value) best = i;
  }
  return best;
}

}  // namespace

void MultiStartOptions::validate() const {
  require(restarts >= 0, "MultiStartOptions.restarts must be >= 0, got ", restarts);
  require(threads >= 1 && threads <= 256, "MultiStartOptions.threads must be in [1, 256], got ",
          threads);
}

Eigen::MatrixXd multistart_points(const Bounds& bounds, const Eigen::VectorXd& x0, int restarts,
                                  std::uint64_t seed) {
  bounds.validate();
  bounds.require_inside(x0, "x0");
  require(restarts >= 0, "MultiStartOptions.restarts must be >= 0, got ", restarts);
  std::mt19937_64 generator(seed);
  Eigen::MatrixXd points(x0.size(), restarts + 1);
  points.col(0) = x0;
  // Start by start, so that start j is the same whatever the number of restarts.
  for (int j = 1; j <= restarts; ++j) {
    for (Eigen::Index i = 0; i < x0.size(); ++i) {
      const double u = unit_uniform(generator);
      const double x = bounds.lower[i] + (bounds.upper[i] - bounds.lower[i]) * u;
      points(i, j) = std::min(x, bounds.upper[i]);  // rounding may not leave the box
    }
  }
  return points;
}

MultiStartSummary minimize_multistart(
    const std::function<std::unique_ptr<Objective>()>& make_objective, const Optimizer& optimizer,
    const Bounds& bounds, const Eigen::VectorXd& x0, const MultiStartOptions& options) {
  options.validate();
  require(static_cast<bool>(make_objective), "minimize_multistart: make_objective is empty");
  const auto started = std::chrono::steady_clock::now();
  const Eigen::MatrixXd points = multistart_points(bounds, x0, options.restarts, options.seed);
  const int count = static_cast<int>(points.cols());

  std::vector<OptimizationSummary> results(count);
  std::vector<std::exception_ptr> errors(count);
  // Starts are claimed in index order, so every start below one that threw has been claimed
  // and run; the lowest-index exception is therefore the same for every thread count.
  SharedEvaluationCache cache;
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  const auto work = [&] {
    while (!failed.load()) {
      const int i = next.fetch_add(1);
      if (i >= count) return;
      try {
        std::unique_ptr<Objective> inner = make_objective();
        require(inner != nullptr, "minimize_multistart: make_objective returned null for start ",
                i);
        const auto f = std::make_unique<CachedObjective>(std::move(inner), cache);
        const Eigen::VectorXd start = points.col(i);
        results[i] = minimize_with_corner_probe(optimizer, *f, bounds, start);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  {
    ThreadGroup helpers;
    const int threads = std::min(options.threads, count);
    try {
      for (int t = 1; t < threads; ++t) helpers.start(work);
    } catch (...) {
      failed = true;  // could not start a thread: let the running ones finish, then report
      helpers.join();
      throw;
    }
    work();
  }
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }

  MultiStartSummary summary;
  summary.best_start = choose_best(results);
  summary.best = results[summary.best_start];
  for (const auto& r : results) summary.total_evaluations += r.evaluations;
  summary.cache_hits = cache.hits();
  summary.starts = std::move(results);
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace ilosa::hyperopt
