#pragma once
// examples/extending/reach_task.hpp: a user's own task: carry the hand through free space from a
// start point to a goal (no contact, so no scene), in the intended time. Success: the TCP within
// the tolerance of the goal; the episode is done once it is there at rest. Its parameters are
// declared once with units and ranges, so a config that names a wrong key or value is refused
// when it is read, naming the task, the key and the value.
#include <memory>
#include <string>
#include <vector>

#include <tasks/start_pose.hpp>
#include <tasks/task.hpp>
#include <tasks/task_registry.hpp>

namespace user_tasks {

class ReachTask final : public ilosa::tasks::Task {
 public:
  explicit ReachTask(const ilosa::tasks::ParameterMap& given)
      : parameters_("reach", specs(), given),
        start_W_(parameters_.get("start_x_m"), parameters_.get("start_y_m"), 0.35),
        goal_W_(parameters_.get("goal_x_m"), parameters_.get("goal_y_m"), 0.35),
        q_start_(ilosa::tasks::joint_configuration_for(start_W_, Q_WE_)) {}

  static std::vector<ilosa::tasks::ParameterSpec> specs() {
    return {
        {"start_x_m", 0.45, 0.3, 0.6, "start TCP position in W, x (m); z is 0.35 m"},
        {"start_y_m", -0.15, -0.3, 0.3, "start TCP position, y (m)"},
        {"goal_x_m", 0.45, 0.3, 0.6, "goal TCP position, x (m)"},
        {"goal_y_m", 0.15, -0.3, 0.3, "goal TCP position, y (m)"},
        {"goal_tolerance_m", 0.02, 0.005, 0.1, "success radius about the goal (m)"},
        {"duration_s", 4.0, 1.0, 30.0, "duration of the intended motion (s)"},
    };
  }

  std::string name() const override { return "reach"; }
  const ilosa::tasks::TaskParameters& parameters() const override { return parameters_; }

  ilosa::control::SimbodyPandaOptions robot_options() const override {
    ilosa::control::SimbodyPandaOptions options;
    options.q_initial_rad = q_start_;
    return options;
  }

  void build_scene(ilosa::control::SimbodyPanda& /*robot*/) override {}  // free space

  // One straight path for every demonstration: the teacher's own variation is enough here.
  ilosa::tasks::TaskIntent intent(int /*demonstration_index*/) const override {
    ilosa::tasks::TaskIntent intent;
    intent.path = {{0.0, start_W_}, {parameters_.get("duration_s"), goal_W_}};
    intent.Q_WE = Q_WE_;
    intent.goal_W_m = goal_W_;
    intent.goal_tolerance_m = parameters_.get("goal_tolerance_m");
    return intent;
  }

  void reset(ilosa::control::SimbodyPanda& robot) override {
    robot.set_mode(ilosa::control::ControlMode::kImpedance);
    ilosa::control::ImpedanceCommand hold;
    hold.p_WD = start_W_;
    hold.Q_WD = Q_WE_;
    robot.set_command(hold);
    robot.set_joint_state(q_start_, ilosa::control::Vector7d::Zero());
    robot.set_gripper_width(0.08);
    start_time_s_ = robot.state().time_s;
    progress_ = ilosa::tasks::TaskProgress{};
    observe(robot.state(), robot);
  }

  void observe(const ilosa::control::RobotState& state,
               ilosa::control::SimbodyPanda& /*robot*/) override {
    constexpr double kRestSpeedMps = 0.02;
    progress_.time_s = state.time_s - start_time_s_;
    progress_.goal_error_m = (state.p_WE_m - goal_W_).norm();
    progress_.success = progress_.goal_error_m <= parameters_.get("goal_tolerance_m");
    progress_.done = progress_.success && state.V_WE.head<3>().norm() < kRestSpeedMps;
  }

  ilosa::tasks::TaskProgress progress() const override { return progress_; }

 private:
  ilosa::tasks::TaskParameters parameters_;
  const Eigen::Quaterniond Q_WE_{0.0, 1.0, 0.0, 0.0};  // (w, x, y, z): the hand pointing down
  Eigen::Vector3d start_W_, goal_W_;
  ilosa::control::Vector7d q_start_;
  double start_time_s_ = 0.0;
  ilosa::tasks::TaskProgress progress_;
};

/// Adds "reach" to the task registry; call once before reading experiment configs.
inline void register_reach_task() {
  ilosa::tasks::task_registry().add(
      "reach", "free-space reach from a start to a goal (a user's task)",
      [](const ilosa::tasks::ParameterMap& parameters) -> std::unique_ptr<ilosa::tasks::Task> {
        return std::make_unique<ReachTask>(parameters);
      });
}

}  // namespace user_tasks
