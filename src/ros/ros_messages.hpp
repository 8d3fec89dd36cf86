#pragma once
// Conversion between ROS messages and the core's types, with validation: every reader throws
// ilosa::InvalidInput naming the topic, the field and the value (a NaN, a wrong array length, a
// non-unit quaternion), so a bad message is logged and dropped and never reaches a controller.
// Writers take values that are already valid.
#include <array>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Vector3.h>
#include <geometry_msgs/WrenchStamped.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Joy.h>
#include <std_msgs/Float32MultiArray.h>
#include <visualization_msgs/Marker.h>

#include "control/impedance_command.hpp"
#include "control/robot.hpp"

namespace ilosa::ros_bridge {

struct Pose {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond Q = Eigen::Quaterniond::Identity();  ///< normalised
};

/// A pose: finite position, quaternion of norm 1 ± 0.01 (normalised on return).
Pose read_pose(const geometry_msgs::PoseStamped& msg, const std::string& topic);
/// Joint positions 0–6 (the arm); 7 or more entries (the Panda publishes 9 with the fingers), all
/// finite. Velocities likewise when present.
control::Vector7d read_joint_positions(const sensor_msgs::JointState& msg,
                                       const std::string& topic);
/// The finger opening (m): the sum of entries 7 and 8 when present, else -1.
double read_gripper_width(const sensor_msgs::JointState& msg);
/// The SpaceNavigator offset: finite, each axis clamped to [−1, 1] (spacenav_node scales by its
/// full_scale, so a hard push can read slightly beyond 1).
Eigen::Vector3d read_offset(const geometry_msgs::Vector3& msg, const std::string& topic);
/// buttons[0] and buttons[1]; at least two buttons.
std::array<bool, 2> read_buttons(const sensor_msgs::Joy& msg, const std::string& topic);
/// [Kx, Ky, Kz, Krx, Kry, Krz, K_null]: exactly 7 finite, non-negative entries (bounds are the
/// controller's business: control::validate).
std::array<double, 7> read_stiffness(const std_msgs::Float32MultiArray& msg,
                                     const std::string& topic);
/// The null-space joint target: exactly 7 finite entries (rad).
control::Vector7d read_configuration(const std_msgs::Float32MultiArray& msg,
                                     const std::string& topic);
/// A wrench [force; moment] in the base frame, finite.
control::Vector6d read_wrench(const geometry_msgs::WrenchStamped& msg, const std::string& topic);

geometry_msgs::PoseStamped pose_message(const Eigen::Vector3d& p_m, const Eigen::Quaterniond& Q,
                                        const std::string& frame);
std_msgs::Float32MultiArray stiffness_message(const control::ImpedanceCommand& command);
std_msgs::Float32MultiArray configuration_message(const control::Vector7d& q_rad);
/// Names panda_joint1…7 and panda_finger_joint1/2 (each finger half the width), as franka_ros.
sensor_msgs::JointState joint_state_message(const control::RobotState& state);
geometry_msgs::WrenchStamped wrench_message(const control::Vector6d& F, const std::string& frame);
/// The translational stiffness as an ellipsoid at the attractor for RViz: semi-axes
/// proportional to K (0.1 m at 1000 N/m), a sphere when K is isotropic.
visualization_msgs::Marker stiffness_ellipsoid_message(const control::ImpedanceCommand& command,
                                                       const std::string& frame);

}  // namespace ilosa::ros_bridge
