#pragma once
// `wipe-board` (experiment C of the ILoSA paper): wipe a target area of a horizontal board with
// a sponge held by the gripper, in a periodic motion of at least `loops` loops, pressing normal
// to the board. The board is a custom scene force (wipe_board_contact.hpp: sponge compression
// with friction), so the task knows the normal force at every instant; the area is divided into
// cells, and a loop has wiped the area when every cell lay under the pad while it pressed with
// at least min_force_n (wipe_board_loops.hpp).
//
// Success: `loops` loops that each wiped the whole area. The variant `obstacle: 1` adds a shelf
// above the board's far side (+y): the arm's spheres (the hand's sides, 7 cm either side of the
// TCP along the fingers, which point along y) and the held pad collide with it
// (control::ObstacleBox), so it limits the loop's extent; the intent then flattens the loop to
// keep 5 mm clear, and the progress reports every hit.
//
// The intent: from the start 5 cm above the loop's first point, down onto the board, `loops`
// ellipses around the area's centre at the TCP height of a pad compressed by press_force_n,
// going on 40° past the last turn, where it ends (the goal). A force region over the area asks for
// press_force_n downwards. Demonstrations with index > 0 vary the ellipse (semi-axes, centre,
// period) by a seeded few per cent.
#include <memory>

#include "tasks/task.hpp"
#include "tasks/wipe_board_contact.hpp"
#include "tasks/wipe_board_loops.hpp"

namespace ilosa::tasks {

class WipeBoardTask final : public Task {
 public:
  /// Throws ilosa::InvalidInput for an unknown key, a value out of range, or a loop that does
  /// not fit the board or cannot wipe the area (naming the values).
  explicit WipeBoardTask(const ParameterMap& parameters);

  static std::vector<ParameterSpec> parameter_specs();

  std::string name() const override { return "wipe-board"; }
  const TaskParameters& parameters() const override { return parameters_; }
  control::SimbodyPandaOptions robot_options() const override;
  void build_scene(control::SimbodyPanda& robot) override;
  TaskIntent intent(int demonstration_index) const override;
  void reset(control::SimbodyPanda& robot) override;
  void observe(const control::RobotState& state, control::SimbodyPanda& robot) override;
  TaskProgress progress() const override;

  /// The loops so far (segmentation, per-loop coverage, resampled TCP paths).
  const WipeLoopTracker& loop_tracker() const { return tracker_; }
  const SpongeBoardContact& contact() const { return contact_; }
  bool has_obstacle() const { return obstacle_enabled_; }
  const control::ObstacleBox& obstacle() const { return obstacle_; }
  /// The ellipse of the nominal intent (semi-axes in x and y, m), after the obstacle's limit.
  Eigen::Vector2d loop_semi_axes_m() const { return semi_axes_m_; }
  /// TCP height on the board when the pad presses with `force_n`.
  double tcp_height_pressing(double force_n) const;
  /// Start TCP position of every episode.
  Eigen::Vector3d start_position() const;

 private:
  TaskParameters parameters_;
  SpongeBoardContact contact_;
  control::ObstacleBox obstacle_;
  bool obstacle_enabled_ = false;
  int obstacle_index_ = -1;  ///< in the robot the scene was built in
  WipeLoopTracker tracker_;
  Eigen::Vector2d semi_axes_m_;
  control::Vector7d q_start_rad_;
  Eigen::Vector3d goal_W_m_;  // of the nominal intent
  double episode_start_s_ = 0.0;
  TaskProgress progress_;
  double obstacle_contact_s_ = 0.0;
  double obstacle_max_force_n_ = 0.0;
  int obstacle_hits_ = 0;
  bool obstacle_touching_ = false;
  double max_normal_force_n_ = 0.0;
  double max_contact_force_n_ = 0.0;  ///< board + shelf on the hand, over the episode
  double last_observe_s_ = -1.0;
};

/// The registry's factory for "wipe-board".
std::unique_ptr<Task> make_wipe_board_task(const ParameterMap& parameters);

}  // namespace ilosa::tasks
