// Reading ROS messages: every malformed field is refused with a message naming the topic, the
// field and the value; valid ones convert exactly; writers produce what the controller reads.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "ros/ros_messages.hpp"

namespace ilosa::ros_bridge {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

geometry_msgs::PoseStamped unit_pose() {
  geometry_msgs::PoseStamped msg;
  msg.pose.position.x = 0.3;
  msg.pose.position.y = -0.1;
  msg.pose.position.z = 0.4;
  msg.pose.orientation.x = 1.0;
  return msg;
}

TEST(RosMessages, PoseIsReadAndNormalised) {
  geometry_msgs::PoseStamped msg = unit_pose();
  msg.pose.orientation.x = 1.004;  // within the tolerance: normalised
  const Pose pose = read_pose(msg, "/cartesian_pose");
  EXPECT_DOUBLE_EQ(pose.p_m.y(), -0.1);
  EXPECT_NEAR(pose.Q.norm(), 1.0, 1e-12);
  EXPECT_NEAR(pose.Q.x(), 1.0, 1e-12);
}

TEST(RosMessages, PoseWithNaNOrNonUnitQuaternionIsRefusedNamingTheField) {
  geometry_msgs::PoseStamped msg = unit_pose();
  msg.pose.position.y = kNaN;
  EXPECT_EQ(error_of([&] { read_pose(msg, "/cartesian_pose"); }),
            "/cartesian_pose: pose.position.y must be finite, got nan");
  msg = unit_pose();
  msg.pose.orientation.w = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { read_pose(msg, "/equilibrium_pose"); }),
            "/equilibrium_pose: pose.orientation.w must be finite, got inf");
  msg = unit_pose();
  msg.pose.orientation.x = 0.0;  // all zero
  EXPECT_EQ(error_of([&] { read_pose(msg, "/cartesian_pose"); }),
            "/cartesian_pose: pose.orientation must be a unit quaternion, got norm 0");
}

TEST(RosMessages, StiffnessNeedsSevenFiniteNonNegativeEntries) {
  std_msgs::Float32MultiArray msg;
  msg.data = {600, 600, 600, 30, 30, 30};
  EXPECT_EQ(error_of([&] { read_stiffness(msg, "/stiffness"); }),
            "/stiffness: data [Kx, Ky, Kz, Krx, Kry, Krz, K_null] must have 7 entries, got 6");
  msg.data = {600, 600, 600, 30, 30, 30, -1};
  EXPECT_EQ(error_of([&] { read_stiffness(msg, "/stiffness"); }),
            "/stiffness: data[6] must be a finite stiffness >= 0, got -1");
  msg.data = {600, 600, static_cast<float>(kNaN), 30, 30, 30, 0};
  EXPECT_EQ(error_of([&] { read_stiffness(msg, "/stiffness"); }),
            "/stiffness: data[2] must be a finite stiffness >= 0, got nan");
  msg.data = {600, 500, 400, 30, 20, 10, 5};
  const std::array<double, 7> K = read_stiffness(msg, "/stiffness");
  EXPECT_EQ(K[1], 500.0);
  EXPECT_EQ(K[6], 5.0);
}

TEST(RosMessages, ConfigurationNeedsSevenFiniteJoints) {
  std_msgs::Float32MultiArray msg;
  msg.data = {0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(error_of([&] { read_configuration(msg, "/equilibrium_configuration"); }),
            "/equilibrium_configuration: data (7 joint positions) must have 7 entries, got 8");
  msg.data = {0, 0, 0, static_cast<float>(kNaN), 0, 0, 0};
  EXPECT_EQ(error_of([&] { read_configuration(msg, "/equilibrium_configuration"); }),
            "/equilibrium_configuration: data[3] must be finite, got nan");
}

TEST(RosMessages, JointStatesTakeTheArmAndTheFingers) {
  sensor_msgs::JointState msg;
  msg.position = {0, 1, 2, 3, 4, 5};
  EXPECT_EQ(error_of([&] { read_joint_positions(msg, "/joint_states"); }),
            "/joint_states: position must have at least 7 entries (the arm), got 6");
  msg.position = {0, 1, 2, 3, 4, 5, 6, 0.02, 0.03};
  EXPECT_EQ(read_joint_positions(msg, "/joint_states")[6], 6.0);
  EXPECT_DOUBLE_EQ(read_gripper_width(msg), 0.05);
  msg.position[4] = kNaN;
  EXPECT_EQ(error_of([&] { read_joint_positions(msg, "/joint_states"); }),
            "/joint_states: position[4] must be finite, got nan");
}

TEST(RosMessages, SpacenavOffsetIsClampedAndButtonsNeedTwo) {
  geometry_msgs::Vector3 offset;
  offset.x = 1.3;
  offset.y = -0.5;
  offset.z = -2.0;
  EXPECT_EQ(read_offset(offset, "/spacenav/offset"), Eigen::Vector3d(1.0, -0.5, -1.0));
  offset.y = kNaN;
  EXPECT_EQ(error_of([&] { read_offset(offset, "/spacenav/offset"); }),
            "/spacenav/offset: y must be finite, got nan");
  sensor_msgs::Joy joy;
  joy.buttons = {1};
  EXPECT_EQ(error_of([&] { read_buttons(joy, "/spacenav/joy"); }),
            "/spacenav/joy: buttons must have at least 2 entries, got 1");
  joy.buttons = {0, 1};
  EXPECT_EQ(read_buttons(joy, "/spacenav/joy"), (std::array<bool, 2>{false, true}));
}

TEST(RosMessages, CommandWritersCarryTheCommand) {
  ros::Time::init();  // the writers stamp messages; no master in this test
  control::ImpedanceCommand command;
  command.stiffness << 1, 2, 3, 4, 5, 6;
  command.k_ns_nm_per_rad = 7;
  const std_msgs::Float32MultiArray K = stiffness_message(command);
  ASSERT_EQ(K.data.size(), 7u);
  EXPECT_EQ(K.data[0], 1.0f);
  EXPECT_EQ(K.data[6], 7.0f);
  EXPECT_EQ(read_stiffness(K, "/stiffness")[5], 6.0);
  const geometry_msgs::PoseStamped pose = pose_message(command.p_WD, command.Q_WD, "map");
  EXPECT_EQ(pose.header.frame_id, "map");
  EXPECT_EQ(read_pose(pose, "/equilibrium_pose").p_m, command.p_WD);
  control::RobotState state;
  state.q_rad << 0, 1, 2, 3, 4, 5, 6;
  state.gripper_width_m = 0.06;
  const sensor_msgs::JointState joints = joint_state_message(state);
  ASSERT_EQ(joints.position.size(), 9u);
  EXPECT_EQ(joints.name[0], "panda_joint1");
  EXPECT_DOUBLE_EQ(read_gripper_width(joints), 0.06);
}

}  // namespace
}  // namespace ilosa::ros_bridge
