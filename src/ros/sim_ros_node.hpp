#pragma once
// `ilosa sim-ros`: the simulated Panda with a task's scene standing in for the real arm and
// its controller (franka_human_friendly_controllers) on the same topics. Each control tick, in
// real time: take the newest valid /equilibrium_pose, /stiffness, /equilibrium_configuration,
// run the project's Cartesian impedance controller and the dynamics one period, publish
// /cartesian_pose and /force_torque_ext (every tick, as the controller does), /joint_states
// (at joint_state_rate_hz) and the task's progress (10 Hz). A person's hand arrives on
// /ilosa/hand_wrench. Invalid messages are logged, counted and ignored: the previous command
// stays in force (the controller's own rule).
#include <atomic>
#include <memory>
#include <string>

namespace ros {
class NodeHandle;
}

namespace ilosa::ros_bridge {

struct SimRosOptions {
  std::string task = "unplug";
  /// Control rate (Hz): the controller and the published state; the dynamics keep a step of at
  /// most 1 ms (substeps) at lower rates.
  double rate_hz = 1000.0;
  double joint_state_rate_hz = 100.0;
  /// A hand wrench older than this is gone: the person let go (s).
  double hand_wrench_timeout_s = 0.05;
  /// A hand wrench beyond this force is rejected as not a person's (N).
  double max_hand_force_n = 150.0;
  /// Stop after this much simulated time (s); 0 runs until shutdown.
  double duration_s = 0.0;
  /// Throws ilosa::InvalidInput naming the option.
  void validate() const;
};

struct SimRosStats {
  long ticks = 0;
  long missed_deadlines = 0;  ///< ticks that finished after the next tick was due
  double max_lateness_s = 0.0;
  long rejected_messages = 0;  ///< invalid messages on the command and hand topics
  long rejected_commands = 0;  ///< valid messages the controller refused (control::validate)
  long diverged = 0;           ///< times the dynamics diverged (the task was reset)
  double wall_s = 0.0;
  double simulated_s = 0.0;
};

class SimRosNode {
 public:
  SimRosNode(ros::NodeHandle& node, const SimRosOptions& options);
  ~SimRosNode();
  SimRosNode(const SimRosNode&) = delete;
  SimRosNode& operator=(const SimRosNode&) = delete;

  /// Runs in real time until `stop` turns true, ROS shuts down or duration_s has passed.
  SimRosStats run(const std::atomic<bool>& stop);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ilosa::ros_bridge
