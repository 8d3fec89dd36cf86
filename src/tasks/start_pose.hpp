#pragma once
// The joint configuration that puts the TCP at a task's start pose, so that a task can state
// its start as a TCP pose (the plug in its socket, the pusher behind the box) and give the robot
// the joints (SimbodyPandaOptions::q_initial_rad, and reset()).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/panda_parameters.hpp"
#include "control/types.hpp"

namespace ilosa::tasks {

/// Damped least squares on the nominal Panda model from `q_seed`, with the remaining freedom
/// pulled towards the seed (null-space step), 0.15 rad inside the joint limits. Throws
/// ilosa::InvalidInput naming the pose if it does not reach 0.1 mm and 1 mrad (out of reach).
control::Vector7d joint_configuration_for(
    const Eigen::Vector3d& p_WE_m, const Eigen::Quaterniond& Q_WE,
    const control::Vector7d& q_seed = control::panda_parameters().q_start_rad);

}  // namespace ilosa::tasks
