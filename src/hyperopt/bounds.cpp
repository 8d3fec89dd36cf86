#include "hyperopt/bounds.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::hyperopt {

void Bounds::validate() const {
  require(lower.size() > 0, "bounds: lower is empty; need one entry per parameter");
  require(lower.size() == upper.size(), "bounds: lower has ", lower.size(),
          " entries but upper has ", upper.size());
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    require(std::isfinite(lower[i]), "bounds.lower[", i, "] must be finite, got ", lower[i]);
    require(std::isfinite(upper[i]), "bounds.upper[", i, "] must be finite, got ", upper[i]);
    require(lower[i] < upper[i], "bounds.lower[", i, "] = ", lower[i], " must be < bounds.upper[",
            i, "] = ", upper[i]);
  }
}

void Bounds::require_inside(const Eigen::VectorXd& x, const char* what) const {
  require(x.size() == lower.size(), what, " has ", x.size(), " entries but the bounds have ",
          lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    require(std::isfinite(x[i]), what, "[", i, "] must be finite, got ", x[i]);
    require(lower[i] <= x[i] && x[i] <= upper[i], what, "[", i, "] = ", x[i],
            " is outside the bounds [", lower[i], ", ", upper[i], "]");
  }
}

bool Bounds::contains(const Eigen::VectorXd& x) const {
  return x.size() == lower.size() && (x.array() >= lower.array()).all() &&
         (x.array() <= upper.array()).all();
}

Eigen::VectorXd Bounds::clamp(const Eigen::VectorXd& x) const {
  return x.cwiseMax(lower).cwiseMin(upper);
}

double Bounds::projected_gradient_norm(const Eigen::VectorXd& x, const Eigen::VectorXd& g) const {
  const Eigen::VectorXd step = x - clamp(x - g);
  return step.lpNorm<Eigen::Infinity>();
}

}  // namespace ilosa::hyperopt
