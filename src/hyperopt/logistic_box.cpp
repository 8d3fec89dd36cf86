#include "hyperopt/logistic_box.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

// σ(−|z|) = e^−|z| / (1 + e^−|z|), never cancels.
double small_sigmoid(double abs_z) {
  const double e = std::exp(-abs_z);
  return e / (1 + e);
}

}  // namespace

LogisticBox::LogisticBox(const Bounds& bounds)
    : lower_(bounds.lower), upper_(bounds.upper), width_(bounds.upper - bounds.lower) {
  ILOSA_DEMAND(lower_.size() == upper_.size() && (width_.array() > 0).all());
}

void LogisticBox::to_box(const Eigen::Ref<const Eigen::VectorXd>& z,
                         Eigen::Ref<Eigen::VectorXd> x) const {
  ILOSA_DEMAND(z.size() == lower_.size() && x.size() == lower_.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    const double s = small_sigmoid(std::abs(z[i]));
    const double xi = z[i] >= 0 ? upper_[i] - width_[i] * s : lower_[i] + width_[i] * s;
    x[i] = std::clamp(xi, lower_[i], upper_[i]);
  }
}

Eigen::VectorXd LogisticBox::to_box(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  Eigen::VectorXd x(z.size());
  to_box(z, x);
  return x;
}

void LogisticBox::derivative(const Eigen::Ref<const Eigen::VectorXd>& z,
                             Eigen::Ref<Eigen::VectorXd> dx_dz) const {
  ILOSA_DEMAND(z.size() == lower_.size() && dx_dz.size() == lower_.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    // σ(z)(1 − σ(z)) = σ(|z|) σ(−|z|), with both factors computed without cancellation.
    const double s = small_sigmoid(std::abs(z[i]));
    dx_dz[i] = width_[i] * s * (1 - s);
  }
}

Eigen::VectorXd LogisticBox::derivative(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  Eigen::VectorXd d(z.size());
  derivative(z, d);
  return d;
}

Eigen::VectorXd LogisticBox::from_box(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  ILOSA_DEMAND(x.size() == lower_.size());
  Eigen::VectorXd z(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double margin = kStartMargin * width_[i];
    const double xi = std::clamp(x[i], lower_[i] + margin, upper_[i] - margin);
    // Both distances are computed directly so that a point next to either bound keeps its
    // relative accuracy.
    z[i] = std::log(xi - lower_[i]) - std::log(upper_[i] - xi);
  }
  return z;
}

}  // namespace ilosa::hyperopt
