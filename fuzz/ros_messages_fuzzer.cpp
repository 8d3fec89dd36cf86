// The ROS node's message validation (src/ros/ros_messages.hpp, src/transport), on the message
// structs alone (no roscore): any pose, joint state, SpaceNavigator offset or buttons, stiffness
// or null-space array, wrench, or command text gives a value within the documented limits or
// InvalidInput. A command the simulated Panda composes from accepted messages passes
// control::validate or is refused by it, never anything else; an accepted command text reads back
// from its own text form.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>

#include "common/errors.hpp"
#include "control/impedance_command.hpp"
#include "ros/ros_messages.hpp"
#include "transport/remote_command.hpp"

namespace {

namespace rb = ilosa::ros_bridge;

/// A number as a hostile sender picks it: raw bits (NaN, infinities, denormals), an edge value,
/// or something near the valid range (so that the accepting paths are reached too).
double any_number(FuzzedDataProvider& in) {
  static constexpr double kEdges[] = {0.0,    -0.0,   1.0,   -1.0,   0.5,      1.005,
                                      0.995,  1.011,  1e308, -1e308, 4.9e-324, 1e-300,
                                      5000.0, 5000.1, 300.0, 100.0,  1e30,     -1e-12};
  switch (in.ConsumeIntegralInRange<int>(0, 4)) {
    case 0: {
      double value = 0.0;
      std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    case 1:
      return in.PickValueInArray(kEdges);
    case 2:
      return std::numeric_limits<double>::quiet_NaN();
    case 3:
      return in.ConsumeBool() ? std::numeric_limits<double>::infinity()
                              : -std::numeric_limits<double>::infinity();
    default:
      return in.ConsumeFloatingPointInRange<double>(-2.0, 2.0);
  }
}

void require_finite(const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (!v.allFinite()) __builtin_trap();
}

std_msgs::Float32MultiArray float_array(FuzzedDataProvider& in) {
  std_msgs::Float32MultiArray msg;
  msg.data.resize(in.ConsumeIntegralInRange<std::size_t>(0, 9));
  for (auto& value : msg.data) value = static_cast<float>(any_number(in));
  return msg;
}

/// The simulated Panda's side: the pose, stiffness and null-space messages it accepted, composed
/// into one command (as SimRosNode does) and checked as its controller checks them.
void composed_command(FuzzedDataProvider& in) {
  ilosa::control::ImpedanceCommand command;
  try {
    geometry_msgs::PoseStamped pose;
    pose.pose.position.x = any_number(in);
    pose.pose.position.y = any_number(in);
    pose.pose.position.z = any_number(in);
    pose.pose.orientation.w = any_number(in);
    pose.pose.orientation.x = any_number(in);
    pose.pose.orientation.y = any_number(in);
    pose.pose.orientation.z = any_number(in);
    const rb::Pose p = rb::read_pose(pose, "/equilibrium_pose");
    require_finite(p.p_m);
    if (!std::isfinite(p.Q.norm()) || std::abs(p.Q.norm() - 1.0) > 1e-12) __builtin_trap();
    command.p_WD = p.p_m;
    command.Q_WD = p.Q;
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    const auto K = rb::read_stiffness(float_array(in), "/stiffness");
    for (const double k : K)
      if (!std::isfinite(k) || k < 0) __builtin_trap();
    for (int i = 0; i < 6; ++i) command.stiffness[i] = K[static_cast<std::size_t>(i)];
    command.k_ns_nm_per_rad = K[6];
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    command.q_ns_rad = rb::read_configuration(float_array(in), "/equilibrium_configuration");
    require_finite(command.q_ns_rad);
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    ilosa::control::validate(command);
  } catch (const ilosa::InvalidInput&) {
    return;
  }
  const auto sent = ilosa::control::normalised(command);
  require_finite(sent.p_WD);
  require_finite(sent.stiffness);
  if (std::abs(sent.Q_WD.norm() - 1.0) > 1e-12) __builtin_trap();
  const ilosa::control::StiffnessBounds bounds;
  for (int i = 0; i < 3; ++i)
    if (sent.stiffness[i] > bounds.max_translational_n_per_m ||
        sent.stiffness[i + 3] > bounds.max_rotational_nm_per_rad)
      __builtin_trap();
  if (sent.k_ns_nm_per_rad > bounds.max_null_space_nm_per_rad) __builtin_trap();
}

/// The node's side: the robot's state, the 3-D mouse and the external wrench.
void robot_and_mouse(FuzzedDataProvider& in) {
  try {
    sensor_msgs::JointState joints;
    joints.position.resize(in.ConsumeIntegralInRange<std::size_t>(0, 10));
    for (auto& q : joints.position) q = any_number(in);
    require_finite(rb::read_joint_positions(joints, "/joint_states"));
    const double width = rb::read_gripper_width(joints);
    if (!std::isfinite(width)) __builtin_trap();
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    geometry_msgs::Vector3 offset;
    offset.x = any_number(in);
    offset.y = any_number(in);
    offset.z = any_number(in);
    const Eigen::Vector3d u = rb::read_offset(offset, "/spacenav/offset");
    if (!u.allFinite() || u.cwiseAbs().maxCoeff() > 1.0) __builtin_trap();
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    sensor_msgs::Joy joy;
    joy.buttons.resize(in.ConsumeIntegralInRange<std::size_t>(0, 4));
    for (auto& b : joy.buttons) b = in.ConsumeIntegral<std::int32_t>();
    rb::read_buttons(joy, "/spacenav/joy");
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    geometry_msgs::WrenchStamped wrench;
    wrench.wrench.force.x = any_number(in);
    wrench.wrench.force.y = any_number(in);
    wrench.wrench.force.z = any_number(in);
    wrench.wrench.torque.x = any_number(in);
    wrench.wrench.torque.y = any_number(in);
    wrench.wrench.torque.z = any_number(in);
    require_finite(rb::read_wrench(wrench, "/force_torque_ext"));
  } catch (const ilosa::InvalidInput&) {
  }
}

/// `ilosa ros-ctl` words on the command topic (std_msgs/String: any bytes).
void command_text(const std::string& text) {
  ilosa::transport::RemoteCommand command;
  try {
    command = ilosa::transport::parse_remote_command(text);
  } catch (const ilosa::InvalidInput&) {
    return;
  }
  const bool is_save = command.kind == ilosa::transport::RemoteCommandKind::kSave;
  if (is_save == command.path.empty()) __builtin_trap();
  if (is_save) {
    // Nothing of the text is dropped: only white space follows the path.
    const std::size_t at = text.rfind(command.path);
    if (at == std::string::npos ||
        text.find_first_not_of(" \t\n\r\f\v", at + command.path.size()) != std::string::npos)
      __builtin_trap();
  }
  const auto again = ilosa::transport::parse_remote_command(ilosa::transport::to_string(command));
  if (again.kind != command.kind || again.path != command.path) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
      composed_command(in);
      break;
    case 1:
      robot_and_mouse(in);
      break;
    default:
      command_text(in.ConsumeRemainingBytesAsString());
      break;
  }
  return 0;
}
