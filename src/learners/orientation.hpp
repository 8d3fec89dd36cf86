#pragma once
// The saturated slerp of the orientation command (§4): from the current quaternion towards the
// goal quaternion by at most `max_angle_rad` of the quaternion angle θ = arccos|q1·q2|
// (the public code: 10 % of π/2 per step). The goal is flipped to the current hemisphere.
// Quaternions are (w, x, y, z) as everywhere in this project (docs/notation.md).
#include <Eigen/Core>

namespace ilosa::learners {

/// Quaternions as (w, x, y, z); both are normalised first (a zero quaternion is an error).
Eigen::Vector4d saturated_slerp(const Eigen::Vector4d& current, const Eigen::Vector4d& goal,
                                double max_angle_rad);

}  // namespace ilosa::learners
