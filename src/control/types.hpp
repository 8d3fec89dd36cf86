#pragma once
// Fixed-size Eigen types of the 7-DoF arm. Fixed sizes keep one control tick free of heap
// allocations; every interface of src/control uses these names.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ilosa::control {

inline constexpr int kNumJoints = 7;

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector7d = Eigen::Matrix<double, kNumJoints, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix7d = Eigen::Matrix<double, kNumJoints, kNumJoints>;
/// Geometric Jacobian, rows [v; ω] (linear velocity first), columns the joints.
using Jacobian = Eigen::Matrix<double, 6, kNumJoints>;

}  // namespace ilosa::control
