#include "learners/impedance_shaping.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::learners {

ForceSplitRegistry& force_split_registry() {
  static ForceSplitRegistry registry("force split", [](ForceSplitRegistry& r) {
    r.add("one-sided",
          "only a force beyond K Delta_lim moves the attractor onto its limit "
          "(the public code)",
          [] { return ForceSplit::kOneSided; });
    r.add("symmetric", "|f| beyond K Delta_lim is spread, in either direction",
          [] { return ForceSplit::kSymmetric; });
  });
  return registry;
}

ForceSplit force_split_from_string(const std::string& name) {
  return force_split_registry().make(name);
}

std::vector<std::string> force_split_names() { return force_split_registry().names(); }

void split_force(ForceSplit split, const Eigen::Vector3d& stabilizing_force_n,
                 double attractor_distance_limit_m, Eigen::Vector3d& attractor_distance_m,
                 Eigen::Vector3d& stiffness_n_per_m) {
  const double limit = attractor_distance_limit_m;
  for (int i = 0; i < 3; ++i) {
    const double k = stiffness_n_per_m(i);
    const double f = stabilizing_force_n(i) + k * attractor_distance_m(i);
    const bool saturates =
        split == ForceSplit::kSymmetric ? std::abs(f) > k * limit : f > k * limit;
    if (saturates) {
      attractor_distance_m(i) = f >= 0 ? limit : -limit;
      stiffness_n_per_m(i) = std::abs(f) / limit;
    } else if (k > 0) {
      attractor_distance_m(i) += stabilizing_force_n(i) / k;
    }
  }
}

double uncertainty_stiffness_factor(double variance, double prior_variance, double threshold) {
  const double ratio = variance / prior_variance;
  if (!(ratio > threshold)) return 1.0;
  return std::max(0.0, (1.0 - ratio) / (1.0 - threshold));
}

}  // namespace ilosa::learners
