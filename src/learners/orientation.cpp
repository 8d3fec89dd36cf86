#include "learners/orientation.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::learners {

Eigen::Vector4d saturated_slerp(const Eigen::Vector4d& current, const Eigen::Vector4d& goal,
                                double max_angle_rad) {
  require(current.norm() > 0 && goal.norm() > 0, "saturated_slerp: zero quaternion");
  const Eigen::Vector4d q1 = current.normalized();
  Eigen::Vector4d q2 = goal.normalized();
  double inner = q1.dot(q2);
  if (inner < 0) {
    q2 = -q2;
    inner = -inner;
  }
  const double theta = std::acos(std::min(1.0, inner));
  if (!(theta > max_angle_rad)) return q2;
  return (std::sin(theta - max_angle_rad) * q1 + std::sin(max_angle_rad) * q2) / std::sin(theta);
}

}  // namespace ilosa::learners
