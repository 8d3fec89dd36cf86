#pragma once
// Evaluations shared between the starts of a multi-start. Starts that converge to the same
// point (all 21 of ILoSA's reference training do: the optimum is a corner of the box) ask for
// bit-identical x; the cache answers the repeats without evaluating again. Only exact matches
// hit, so the optimisers see exactly the values they would have computed: results and
// evaluation counts do not depend on the cache or on the thread count.
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Core>

#include "hyperopt/objective.hpp"

namespace ilosa::hyperopt {

class SharedEvaluationCache {
 public:
  bool find(const Eigen::VectorXd& x, double& value, Eigen::VectorXd& gradient) const;
  void insert(const Eigen::VectorXd& x, double value, const Eigen::VectorXd& gradient);
  /// Evaluations answered from the cache (depends on thread timing: informational only).
  int hits() const;

 private:
  struct Entry {
    double value;
    Eigen::VectorXd gradient;
  };
  mutable std::mutex mutex_;
  std::map<std::vector<double>, Entry> entries_;
  mutable int hits_ = 0;
};

/// An Objective that consults the shared cache before its own evaluate().
class CachedObjective final : public Objective {
 public:
  CachedObjective(std::unique_ptr<Objective> inner, SharedEvaluationCache& cache)
      : inner_(std::move(inner)), cache_(cache) {}
  int dimension() const override { return inner_->dimension(); }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) override;

 private:
  std::unique_ptr<Objective> inner_;
  SharedEvaluationCache& cache_;
};

}  // namespace ilosa::hyperopt
