#pragma once
// `insert-plug` (experiment D of the ILoSA paper): the gripper holds a plug and must insert it
// into a socket's hole to its full depth. The socket is a custom scene force
// (insert_plug_socket.hpp): a face that stops a plug outside the lateral tolerance (default
// 2 mm), walls with friction inside the hole, and a detent of insertion_force_n that takes a
// push to pass. Success: the plug's tip inside the hole at its full depth (within
// success_depth_margin_m).
//
// The intent: from the start (beside and above the socket) to a point above the hole
// (approach_height_m above the face for the tip), a short pause, then straight down the hole's
// axis to full depth (the goal); a force region over the hole asks for a push past the detent.
// Demonstrations with index > 0 bend the approach by a seeded lateral offset of up to
// path_variation_m at its middle; the descent is the same.
#include <memory>

#include "tasks/insert_plug_socket.hpp"
#include "tasks/task.hpp"

namespace ilosa::tasks {

class InsertPlugTask final : public Task {
 public:
  /// Throws ilosa::InvalidInput for an unknown key or a value out of range (naming both).
  explicit InsertPlugTask(const ParameterMap& parameters);

  static std::vector<ParameterSpec> parameter_specs();

  std::string name() const override { return "insert-plug"; }
  const TaskParameters& parameters() const override { return parameters_; }
  control::SimbodyPandaOptions robot_options() const override;
  void build_scene(control::SimbodyPanda& robot) override;
  TaskIntent intent(int demonstration_index) const override;
  void reset(control::SimbodyPanda& robot) override;
  void observe(const control::RobotState& state, control::SimbodyPanda& robot) override;
  TaskProgress progress() const override;

  const PlugSocketContact& socket() const { return socket_; }
  /// TCP position with the plug's tip at `depth_m` below the face on the hole's axis.
  Eigen::Vector3d tcp_at_depth(double depth_m) const;
  Eigen::Vector3d start_position() const;

 private:
  TaskParameters parameters_;
  PlugSocketContact socket_;
  control::Vector7d q_start_rad_;
  Eigen::Vector3d goal_W_m_;
  double episode_start_s_ = 0.0;
  TaskProgress progress_;
  double max_face_force_n_ = 0.0;
  double max_wall_force_n_ = 0.0;
  double max_axial_force_n_ = 0.0;
  double max_depth_m_ = 0.0;
  double max_contact_force_n_ = 0.0;
  double inserted_at_s_ = -1.0;
};

/// The registry's factory for "insert-plug".
std::unique_ptr<Task> make_insert_plug_task(const ParameterMap& parameters);

}  // namespace ilosa::tasks
