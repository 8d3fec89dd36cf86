#pragma once
// The topic names: those of the authors' panda.py and TU Delft's
// franka_human_friendly_controllers (a contract: a lab's launch files use them), and ours.
namespace ilosa::ros_bridge::topics {

// The controller's side (published by the robot, or by `ilosa sim-ros` standing in for it).
inline constexpr const char* kCartesianPose = "/cartesian_pose";     // geometry_msgs/PoseStamped
inline constexpr const char* kJointStates = "/joint_states";         // sensor_msgs/JointState
inline constexpr const char* kForceTorqueExt = "/force_torque_ext";  // geometry_msgs/WrenchStamped
// The learner's side (published by `ilosa ros-node`, subscribed by the controller).
inline constexpr const char* kEquilibriumPose = "/equilibrium_pose";  // geometry_msgs/PoseStamped
inline constexpr const char* kStiffness = "/stiffness";               // std_msgs/Float32MultiArray
inline constexpr const char* kEquilibriumConfiguration =
    "/equilibrium_configuration";  // std_msgs/Float32MultiArray
inline constexpr const char* kStiffnessEllipsoid =
    "/stiffness_ellipsoid";  // visualization_msgs/Marker
// The person's input device (spacenav_node).
inline constexpr const char* kSpacenavOffset = "/spacenav/offset";  // geometry_msgs/Vector3
inline constexpr const char* kSpacenavJoy = "/spacenav/joy";        // sensor_msgs/Joy
// Ours.
/// Kinesthetic guidance in simulation: the wrench a person's hand applies at the TCP, in the base
/// frame (a real arm feels the hand itself; only `ilosa sim-ros` subscribes).
inline constexpr const char* kHandWrench = "/ilosa/hand_wrench";  // geometry_msgs/WrenchStamped
/// Session commands from `ilosa ros-ctl` (text, as on its command line).
inline constexpr const char* kCommand = "/ilosa/command";  // std_msgs/String
/// The session's phase and the outcome of the last command, latched (JSON text).
inline constexpr const char* kStatus = "/ilosa/status";  // std_msgs/String
/// The simulated task's progress (JSON text: success, goal_error_m, metrics), 10 Hz.
inline constexpr const char* kSimProgress = "/ilosa/sim/progress";  // std_msgs/String
/// Puts the simulated task's scene and the arm back to the start (std_srvs/Trigger).
inline constexpr const char* kSimReset = "/ilosa/sim/reset";

/// The frame the controller's poses are in (panda.py publishes /equilibrium_pose in "map").
inline constexpr const char* kBaseFrame = "map";

}  // namespace ilosa::ros_bridge::topics
