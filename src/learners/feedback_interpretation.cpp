#include "learners/feedback_interpretation.hpp"

#include <cmath>

namespace ilosa::learners {

FeedbackIncrements interpret_feedback(const Eigen::Vector3d& input,
                                      const Eigen::Vector3d& attractor_distance_m,
                                      const Eigen::Vector3d& stiffness_n_per_m,
                                      double attractor_distance_limit_m,
                                      double mean_stiffness_n_per_m) {
  FeedbackIncrements out;
  const double limit = attractor_distance_limit_m;
  for (int i = 0; i < 3; ++i) {
    const double scaled = input(i) * limit;
    if (scaled == 0) continue;
    const double wanted = std::abs(attractor_distance_m(i) + scaled);
    if (wanted > limit || stiffness_n_per_m(i) > mean_stiffness_n_per_m) {
      out.stiffness_n_per_m(i) = stiffness_n_per_m(i) * (wanted / limit - 1.0);
    } else {
      out.attractor_distance_m(i) = scaled;
    }
  }
  return out;
}

bool is_feedback(const Eigen::Vector3d& input, double dead_band) {
  return (input.array().abs() > dead_band).any();
}

}  // namespace ilosa::learners
