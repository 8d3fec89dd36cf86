#include "hyperopt/shared_evaluation_cache.hpp"

namespace ilosa::hyperopt {
namespace {
std::vector<double> key_of(const Eigen::VectorXd& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
}
}  // namespace

bool SharedEvaluationCache::find(const Eigen::VectorXd& x, double& value,
                                 Eigen::VectorXd& gradient) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(key_of(x));
  if (it == entries_.end()) return false;
  value = it->second.value;
  gradient = it->second.gradient;
  ++hits_;
  return true;
}

void SharedEvaluationCache::insert(const Eigen::VectorXd& x, double value,
                                   const Eigen::VectorXd& gradient) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.emplace(key_of(x), Entry{value, gradient});
}

int SharedEvaluationCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

double CachedObjective::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
  double value = 0;
  if (cache_.find(x, value, gradient)) return value;
  value = inner_->evaluate(x, gradient);
  cache_.insert(x, value, gradient);
  return value;
}

}  // namespace ilosa::hyperopt
