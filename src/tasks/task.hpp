#pragma once
// A task of the ILoSA paper in simulation: its scene on the simulated Panda, what a person knows
// about it (TaskIntent: the path, where force is needed, the goal), and its own success test.
//
//   std::unique_ptr<Task> task = make_task("unplug", {{"release_force_n", 30.0}});
//   control::SimbodyPanda robot(task->robot_options());
//   task->build_scene(robot);                     // once, before the first run
//   task->reset(robot);                           // before every episode
//   robot.run(10.0, [&](const control::RobotState& s, control::Robot&) {
//     task->observe(s, robot);                    // every policy tick (100 Hz)
//   });
//   TaskProgress p = task->progress();            // p.success, p.goal_error_m, p.metrics
//
// Tasks know no learner: the experiment runner converts between them.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/robot.hpp"
#include "control/simbody_panda.hpp"
#include "tasks/task_parameters.hpp"

namespace ilosa::tasks {

/// A point of the intended TCP path at a time since the start of the motion.
struct Waypoint {
  double time_s = 0.0;
  Eigen::Vector3d p_WE_m = Eigen::Vector3d::Zero();
};

/// Where the task needs the robot to push: inside the ball (centre, radius) the TCP must apply
/// `force_n` along `direction_W` (unit) to the environment (e.g. pull the plug out: +z, 30 N).
struct ForceRegion {
  Eigen::Vector3d center_W_m = Eigen::Vector3d::Zero();
  double radius_m = 0.02;
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();
  double force_n = 0.0;
};

/// The closest point of a path to a query point.
struct PathPoint {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent_W = Eigen::Vector3d::Zero();  ///< unit direction of motion (0 at rest)
  double time_s = 0.0;                                  ///< path time of that point
  double distance_m = 0.0;                              ///< from the query point
};

/// What a person knows about a task (the scripted teacher acts on it; nothing else may).
struct TaskIntent {
  /// Timed TCP positions in W, strictly increasing times from 0; the first is the task's start
  /// TCP position (where reset() puts the robot). Linear between waypoints.
  std::vector<Waypoint> path;
  /// TCP orientation to hold during the task.
  Eigen::Quaterniond Q_WE = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  Eigen::Vector3d goal_W_m = Eigen::Vector3d::Zero();
  double goal_tolerance_m = 0.03;
  std::vector<ForceRegion> force_regions;
  /// Periodic tasks: the path holds this many repetitions of one loop (1 otherwise).
  int loops = 1;
  double gripper_width_m = 0.08;

  double duration_s() const;
  /// Position on the path at time t (clamped to the path's ends).
  Eigen::Vector3d position_at(double time_s) const;
  /// Closest point over the segments that overlap [time_from_s, time_to_s] (the whole path by
  /// default; periodic tasks search one loop ahead of the progress so far).
  PathPoint closest_point(const Eigen::Vector3d& p_W_m, double time_from_s = 0.0,
                          double time_to_s = std::numeric_limits<double>::infinity()) const;
  /// The first force region containing the point, or nullptr.
  const ForceRegion* force_region_at(const Eigen::Vector3d& p_W_m) const;
  /// Throws ilosa::InvalidInput naming the field (for a task's own checks).
  void validate(const std::string& task_name) const;
};

/// The task's own view of an episode so far (since the last reset()).
struct TaskProgress {
  bool success = false;  ///< the task's success test holds now
  bool done = false;     ///< the episode may stop: success reached and at rest, or unrecoverable
  double goal_error_m = std::numeric_limits<double>::infinity();
  /// Force the task's contacts (detent, pusher, board) apply to the TCP, in W (N); the robot's
  /// F_ext_WE does not include scene contact.
  Eigen::Vector3d contact_force_W_n = Eigen::Vector3d::Zero();
  double time_s = 0.0;  ///< since reset()
  /// Task-specific numbers (documented per task in docs/tasks.md), e.g. "released".
  std::map<std::string, double> metrics;
};

class Task {
 public:
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// The registry name ("unplug", "push-box", …).
  virtual std::string name() const = 0;
  /// The validated parameters the task was made with (defaults filled in).
  virtual const TaskParameters& parameters() const = 0;
  /// Options to construct the robot with: start joint configuration, substeps the contact
  /// needs. The runner may change fields the task does not care about (e.g. the controller).
  virtual control::SimbodyPandaOptions robot_options() const = 0;
  /// Adds bodies, contact surfaces, hand shapes and scene forces; once, before the first run.
  virtual void build_scene(control::SimbodyPanda& robot) = 0;
  /// The intent for demonstration `index` (0, 1, …): the same goal, paths varied per index
  /// deterministically (index 0 is the nominal path, also the one corrections refer to).
  virtual TaskIntent intent(int demonstration_index) const = 0;
  /// Puts the scene back to its start for a new episode: bodies (set_body), latches re-armed,
  /// the robot's joints at the start configuration at rest, impedance mode with the command
  /// holding the start pose (default stiffness), gripper at the intent's width. Progress and
  /// the episode clock restart at the robot's current time.
  virtual void reset(control::SimbodyPanda& robot) = 0;
  /// Called every policy tick with the current state; updates the progress and may change the
  /// task's own bodies (push-box's contact-loss variant moves its box away here).
  virtual void observe(const control::RobotState& state, control::SimbodyPanda& robot) = 0;
  virtual TaskProgress progress() const = 0;

 protected:
  Task() = default;
};

}  // namespace ilosa::tasks
