#include "ros/ros_messages.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::ros_bridge {
namespace {

void require_finite(double value, const std::string& topic, const char* field) {
  require(std::isfinite(value), topic, ": ", field, " must be finite, got ", value);
}

template <typename Array>
void require_length(const Array& data, std::size_t expected, const std::string& topic,
                    const char* field) {
  require(data.size() == expected, topic, ": ", field, " must have ", expected, " entries, got ",
          data.size());
}

}  // namespace

Pose read_pose(const geometry_msgs::PoseStamped& msg, const std::string& topic) {
  const auto& p = msg.pose.position;
  const auto& q = msg.pose.orientation;
  require_finite(p.x, topic, "pose.position.x");
  require_finite(p.y, topic, "pose.position.y");
  require_finite(p.z, topic, "pose.position.z");
  require_finite(q.w, topic, "pose.orientation.w");
  require_finite(q.x, topic, "pose.orientation.x");
  require_finite(q.y, topic, "pose.orientation.y");
  require_finite(q.z, topic, "pose.orientation.z");
  Pose pose;
  pose.p_m = Eigen::Vector3d(p.x, p.y, p.z);
  Eigen::Quaterniond Q(q.w, q.x, q.y, q.z);
  const double norm = Q.norm();
  require(std::abs(norm - 1.0) <= 0.01, topic, ": pose.orientation must be a unit quaternion, got ",
          "norm ", norm);
  pose.Q = Q.normalized();
  return pose;
}

control::Vector7d read_joint_positions(const sensor_msgs::JointState& msg,
                                       const std::string& topic) {
  require(msg.position.size() >= 7, topic,
          ": position must have at least 7 entries (the arm), got ", msg.position.size());
  control::Vector7d q;
  for (int i = 0; i < 7; ++i) {
    const double value = msg.position[static_cast<std::size_t>(i)];
    require(std::isfinite(value), topic, ": position[", i, "] must be finite, got ", value);
    q[i] = value;
  }
  return q;
}

double read_gripper_width(const sensor_msgs::JointState& msg) {
  if (msg.position.size() < 9) return -1.0;
  const double width = msg.position[7] + msg.position[8];
  return std::isfinite(width) ? width : -1.0;
}

Eigen::Vector3d read_offset(const geometry_msgs::Vector3& msg, const std::string& topic) {
  require_finite(msg.x, topic, "x");
  require_finite(msg.y, topic, "y");
  require_finite(msg.z, topic, "z");
  return Eigen::Vector3d(msg.x, msg.y, msg.z).cwiseMax(-1.0).cwiseMin(1.0);
}

std::array<bool, 2> read_buttons(const sensor_msgs::Joy& msg, const std::string& topic) {
  require(msg.buttons.size() >= 2, topic, ": buttons must have at least 2 entries, got ",
          msg.buttons.size());
  return {msg.buttons[0] != 0, msg.buttons[1] != 0};
}

std::array<double, 7> read_stiffness(const std_msgs::Float32MultiArray& msg,
                                     const std::string& topic) {
  require_length(msg.data, 7, topic, "data [Kx, Ky, Kz, Krx, Kry, Krz, K_null]");
  std::array<double, 7> K{};
  for (std::size_t i = 0; i < 7; ++i) {
    const double value = msg.data[i];
    require(std::isfinite(value) && value >= 0.0, topic, ": data[", i,
            "] must be a finite stiffness >= 0, got ", value);
    K[i] = value;
  }
  return K;
}

control::Vector7d read_configuration(const std_msgs::Float32MultiArray& msg,
                                     const std::string& topic) {
  require_length(msg.data, 7, topic, "data (7 joint positions)");
  control::Vector7d q;
  for (int i = 0; i < 7; ++i) {
    const double value = msg.data[static_cast<std::size_t>(i)];
    require(std::isfinite(value), topic, ": data[", i, "] must be finite, got ", value);
    q[i] = value;
  }
  return q;
}

control::Vector6d read_wrench(const geometry_msgs::WrenchStamped& msg, const std::string& topic) {
  const auto& f = msg.wrench.force;
  const auto& m = msg.wrench.torque;
  require_finite(f.x, topic, "wrench.force.x");
  require_finite(f.y, topic, "wrench.force.y");
  require_finite(f.z, topic, "wrench.force.z");
  require_finite(m.x, topic, "wrench.torque.x");
  require_finite(m.y, topic, "wrench.torque.y");
  require_finite(m.z, topic, "wrench.torque.z");
  control::Vector6d F;
  F << f.x, f.y, f.z, m.x, m.y, m.z;
  return F;
}

geometry_msgs::PoseStamped pose_message(const Eigen::Vector3d& p_m, const Eigen::Quaterniond& Q,
                                        const std::string& frame) {
  geometry_msgs::PoseStamped msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = frame;
  msg.pose.position.x = p_m.x();
  msg.pose.position.y = p_m.y();
  msg.pose.position.z = p_m.z();
  msg.pose.orientation.w = Q.w();
  msg.pose.orientation.x = Q.x();
  msg.pose.orientation.y = Q.y();
  msg.pose.orientation.z = Q.z();
  return msg;
}

std_msgs::Float32MultiArray stiffness_message(const control::ImpedanceCommand& command) {
  std_msgs::Float32MultiArray msg;
  msg.data.resize(7);
  for (int i = 0; i < 6; ++i) {
    msg.data[static_cast<std::size_t>(i)] = static_cast<float>(command.stiffness[i]);
  }
  msg.data[6] = static_cast<float>(command.k_ns_nm_per_rad);
  return msg;
}

std_msgs::Float32MultiArray configuration_message(const control::Vector7d& q_rad) {
  std_msgs::Float32MultiArray msg;
  msg.data.resize(7);
  for (int i = 0; i < 7; ++i) msg.data[static_cast<std::size_t>(i)] = static_cast<float>(q_rad[i]);
  return msg;
}

sensor_msgs::JointState joint_state_message(const control::RobotState& state) {
  sensor_msgs::JointState msg;
  msg.header.stamp = ros::Time::now();
  for (int i = 0; i < 7; ++i) {
    msg.name.push_back("panda_joint" + std::to_string(i + 1));
    msg.position.push_back(state.q_rad[i]);
    msg.velocity.push_back(state.qd_rad_per_s[i]);
    msg.effort.push_back(state.tau_J_nm[i]);
  }
  for (int finger = 1; finger <= 2; ++finger) {
    msg.name.push_back("panda_finger_joint" + std::to_string(finger));
    msg.position.push_back(0.5 * state.gripper_width_m);
    msg.velocity.push_back(0.0);
    msg.effort.push_back(0.0);
  }
  return msg;
}

geometry_msgs::WrenchStamped wrench_message(const control::Vector6d& F, const std::string& frame) {
  geometry_msgs::WrenchStamped msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = frame;
  msg.wrench.force.x = F[0];
  msg.wrench.force.y = F[1];
  msg.wrench.force.z = F[2];
  msg.wrench.torque.x = F[3];
  msg.wrench.torque.y = F[4];
  msg.wrench.torque.z = F[5];
  return msg;
}

visualization_msgs::Marker stiffness_ellipsoid_message(const control::ImpedanceCommand& command,
                                                       const std::string& frame) {
  constexpr double kMetresPerNPerM = 0.1 / 1000.0;
  constexpr double kMinimumAxisM = 0.005;  // a zero stiffness stays visible as a flat disc
  visualization_msgs::Marker msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = frame;
  msg.ns = "ilosa";
  msg.id = 0;
  msg.type = visualization_msgs::Marker::SPHERE;
  msg.action = visualization_msgs::Marker::ADD;
  msg.pose.position.x = command.p_WD.x();
  msg.pose.position.y = command.p_WD.y();
  msg.pose.position.z = command.p_WD.z();
  msg.pose.orientation.w = 1.0;  // the stiffness is diagonal in the base frame
  msg.scale.x = std::max(kMinimumAxisM, 2.0 * kMetresPerNPerM * command.stiffness[0]);
  msg.scale.y = std::max(kMinimumAxisM, 2.0 * kMetresPerNPerM * command.stiffness[1]);
  msg.scale.z = std::max(kMinimumAxisM, 2.0 * kMetresPerNPerM * command.stiffness[2]);
  msg.color.r = 0.2f;
  msg.color.g = 0.5f;
  msg.color.b = 1.0f;
  msg.color.a = 0.5f;
  return msg;
}

}  // namespace ilosa::ros_bridge
