#pragma once
// One teaching protocol, run the same way over ROS and in-process on the session core: the
// scripted teacher demonstrates once, the learner trains, the teacher corrects
// `correction_rounds` runs of `run_s` from the task's start, and a last run of `run_s` without
// corrections is evaluated by the task.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <nlohmann/json.hpp>

namespace ilosa::test {

struct TeachingProtocol {
  std::string task = "unplug";
  std::string profile = "expert";
  std::uint64_t seed = 1;
  int correction_rounds = 1;
  double run_s = 10.0;
  /// The learner config both sides use (`ilosa ros-node --config`).
  std::string learner_config = std::string(ILOSA_SOURCE_DIR) + "/tests/ros/unplug-learner.yaml";
};

struct InProcessResult {
  bool success = false;
  double goal_error_m = 0.0;
  double released = 0.0;
  nlohmann::json model;  ///< the taught model (learners::model_to_json)
  /// Where the teacher labelled the goal (the TCP at each press), over all correction rounds.
  std::vector<Eigen::Vector3d> goal_labels_m;
};

/// The protocol on a simulated session (make_simulated_session), the teacher acting at the
/// session's 100 Hz through its inputs (hand force, teleoperation, goal).
InProcessResult teach_in_process(const TeachingProtocol& protocol);

/// The whole text of a file ("" if it cannot be read).
std::string read_text(const std::string& path);

}  // namespace ilosa::test
