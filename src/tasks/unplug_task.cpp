#include "tasks/unplug_task.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "tasks/seeded_random.hpp"
#include "tasks/start_pose.hpp"

namespace ilosa::tasks {
namespace {

std::vector<ParameterSpec> unplug_specs() {
  return {
      {"release_force_n", 30.0, 1.0, 200.0, "pull force at which the detent lets go (N)"},
      {"detent_stiffness_n_per_m", 1e4, 1e3, 1e5,
       "axial spring of the latched detent (N/m); release travel = release force / this"},
      {"lateral_stiffness_n_per_m", 2000.0, 100.0, 2e4,
       "lateral springs of the socket while the plug is in it (N/m)"},
      {"socket_damping_ns_per_m", 50.0, 0.0, 500.0,
       "damping of the socket's springs, the plug's friction in it (Ns/m)"},
      {"socket_depth_m", 0.015, 0.002, 0.05, "plug length inside the socket (m)"},
      {"socket_x_m", 0.45, 0.25, 0.7, "seated plug (TCP) position in W, x (m)"},
      {"socket_y_m", 0.0, -0.4, 0.4, "seated plug position, y (m)"},
      {"socket_z_m", 0.2, 0.05, 0.6, "seated plug position, z (m)"},
      {"goal_dx_m", 0.0, -0.4, 0.4, "goal relative to the seat, x (m)"},
      {"goal_dy_m", 0.25, -0.4, 0.4, "goal relative to the seat, y (m)"},
      {"goal_dz_m", 0.15, -0.1, 0.4, "goal relative to the seat, z (m)"},
      {"goal_tolerance_m", 0.03, 0.005, 0.2, "success radius about the goal (m)"},
      {"pull_height_m", 0.08, 0.02, 0.3, "the intended path rises this far before turning (m)"},
      {"duration_s", 6.0, 1.0, 60.0, "duration of the intended motion (s)"},
      {"path_variation_m", 0.03, 0.0, 0.2,
       "demonstrations 1, 2, …: via point moved by up to this much (m)"},
      {"variation_seed", 1.0, 0.0, 1e9, "seed of the demonstrations' path variation", true},
  };
}

/// What the detent force shares with the task (the force runs inside the simulator).
struct DetentState {
  bool released = false;
  double release_time_s = -1.0;      // robot time
  double peak_detent_force_n = 0.0;  // largest holding force while latched
  Eigen::Vector3d force_on_plug_W = Eigen::Vector3d::Zero();
};

constexpr double kRestSpeedMps = 0.02;

class UnplugTask final : public Task {
 public:
  explicit UnplugTask(const ParameterMap& given)
      : parameters_("unplug", unplug_specs(), given), detent_(std::make_shared<DetentState>()) {
    const TaskParameters& p = parameters_;
    seat_W_ = Eigen::Vector3d(p.get("socket_x_m"), p.get("socket_y_m"), p.get("socket_z_m"));
    goal_W_ = seat_W_ + Eigen::Vector3d(p.get("goal_dx_m"), p.get("goal_dy_m"), p.get("goal_dz_m"));
    q_start_ = joint_configuration_for(seat_W_, Q_WE_);
  }

  std::string name() const override { return "unplug"; }
  const TaskParameters& parameters() const override { return parameters_; }

  control::SimbodyPandaOptions robot_options() const override {
    control::SimbodyPandaOptions options;
    options.q_initial_rad = q_start_;
    options.gripper_width_initial_m = kPlugWidthM;
    return options;  // the detent on the ~3 kg hand: ω = 60 rad/s, one 1 ms step is stable
  }

  void build_scene(control::SimbodyPanda& robot) override {
    const double release_n = parameters_.get("release_force_n");
    const double k_d = parameters_.get("detent_stiffness_n_per_m");
    const double k_l = parameters_.get("lateral_stiffness_n_per_m");
    const double c = parameters_.get("socket_damping_ns_per_m");
    const double depth = parameters_.get("socket_depth_m");
    const Eigen::Vector3d seat = seat_W_;
    const Eigen::Vector3d a = Eigen::Vector3d::UnitZ();
    std::shared_ptr<DetentState> detent = detent_;
    robot.add_scene_force([=](control::ForceContext& context) {
      const control::BodyKinematics plug = context.body(control::kHand);
      const Eigen::Vector3d p = plug.X_WB.translation();
      const Eigen::Vector3d v = plug.V_WB.head<3>();
      const double s = (p - seat).dot(a);
      const double v_a = v.dot(a);
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      if (!detent->released && k_d * s > release_n) {
        detent->released = true;
        detent->release_time_s = context.time_s();
      }
      if (!detent->released) {
        f -= (k_d * s + c * v_a) * a;
        detent->peak_detent_force_n = std::max(detent->peak_detent_force_n, k_d * s);
      } else if (s < 0.0) {
        f -= std::max(0.0, k_d * s + c * v_a) * a;  // the floor pushes, never pulls
      }
      if (s < depth) {
        const Eigen::Vector3d r = (p - seat) - s * a;
        const Eigen::Vector3d v_r = v - v_a * a;
        f -= k_l * r + c * v_r;
      }
      detent->force_on_plug_W = f;
      context.apply_force(control::kHand, p, f);
    });
  }

  TaskIntent intent(int demonstration_index) const override {
    require(demonstration_index >= 0, "task 'unplug': demonstration index must be >= 0, got ",
            demonstration_index);
    const double duration = parameters_.get("duration_s");
    const Eigen::Vector3d lift =
        seat_W_ + parameters_.get("pull_height_m") * Eigen::Vector3d::UnitZ();
    Eigen::Vector3d via = 0.5 * (lift + goal_W_) + Eigen::Vector3d(0, 0, 0.03);
    if (demonstration_index > 0) {
      SeededRandom random =
          SeededRandom::derived(static_cast<std::uint64_t>(parameters_.get_int("variation_seed")),
                                static_cast<std::uint64_t>(demonstration_index));
      const double amplitude = parameters_.get("path_variation_m");
      via += Eigen::Vector3d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)) *
             amplitude;
    }
    TaskIntent intent;
    intent.path = {
        {0.0, seat_W_}, {0.35 * duration, lift}, {0.7 * duration, via}, {duration, goal_W_}};
    intent.Q_WE = Q_WE_;
    intent.goal_W_m = goal_W_;
    intent.goal_tolerance_m = parameters_.get("goal_tolerance_m");
    ForceRegion pull;
    pull.center_W_m = seat_W_;
    pull.radius_m = 0.015;
    pull.direction_W = Eigen::Vector3d::UnitZ();
    pull.force_n = parameters_.get("release_force_n");
    intent.force_regions.push_back(pull);
    intent.gripper_width_m = kPlugWidthM;
    return intent;
  }

  void reset(control::SimbodyPanda& robot) override {
    robot.set_mode(control::ControlMode::kImpedance);
    control::ImpedanceCommand hold;
    hold.p_WD = seat_W_;
    hold.Q_WD = Q_WE_;
    robot.set_command(hold);
    robot.set_joint_state(q_start_, control::Vector7d::Zero());
    robot.set_gripper_width(kPlugWidthM);
    *detent_ = DetentState{};
    start_time_s_ = robot.state().time_s;
    peak_speed_after_release_ = 0.0;
    peak_pull_force_n_ = 0.0;
    progress_ = TaskProgress{};
    observe(robot.state(), robot);
  }

  void observe(const control::RobotState& state, control::SimbodyPanda& robot) override {
    const Eigen::Vector3d& p = state.p_WE_m;
    const double speed = state.V_WE.head<3>().norm();
    // The pull over the whole release, until the plug is clear of the socket: the latch's
    // holding force alone never exceeds the release force, so the robot's pull is its
    // impedance spring along the axis (the controller's clip of the position error applied).
    const double axial = (p - seat_W_).z();
    if (axial < parameters_.get("socket_depth_m")) {
      double pull = detent_->released ? 0.0 : detent_->peak_detent_force_n;
      if (robot.mode() == control::ControlMode::kImpedance) {
        const control::ImpedanceCommand& command = robot.command();
        const double clip = robot.options().controller.max_position_error_m;
        pull = std::max(pull,
                        command.stiffness(2) * std::clamp(command.p_WD.z() - p.z(), -clip, clip));
      }
      peak_pull_force_n_ = std::max(peak_pull_force_n_, pull);
    }
    if (detent_->released) peak_speed_after_release_ = std::max(peak_speed_after_release_, speed);
    TaskProgress& out = progress_;
    out.time_s = state.time_s - start_time_s_;
    out.goal_error_m = (p - goal_W_).norm();
    out.success = detent_->released && out.goal_error_m <= parameters_.get("goal_tolerance_m");
    out.done = out.success && speed < kRestSpeedMps;
    out.contact_force_W_n = detent_->force_on_plug_W;
    out.metrics["released"] = detent_->released ? 1.0 : 0.0;
    out.metrics["release_time_s"] =
        detent_->released ? detent_->release_time_s - start_time_s_ : -1.0;
    out.metrics["peak_pull_force_n"] = peak_pull_force_n_;
    out.metrics["peak_detent_force_n"] = detent_->peak_detent_force_n;
    out.metrics["peak_speed_after_release_mps"] = peak_speed_after_release_;
    out.metrics["plug_travel_m"] = (p - seat_W_).dot(Eigen::Vector3d::UnitZ());
  }

  TaskProgress progress() const override { return progress_; }

 private:
  static constexpr double kPlugWidthM = 0.02;  // gripper closed on the plug
  TaskParameters parameters_;
  std::shared_ptr<DetentState> detent_;
  const Eigen::Quaterniond Q_WE_{0.0, 1.0, 0.0, 0.0};  // pointing down, as the start pose
  Eigen::Vector3d seat_W_;
  Eigen::Vector3d goal_W_;
  control::Vector7d q_start_;
  double start_time_s_ = 0.0;
  double peak_speed_after_release_ = 0.0;
  double peak_pull_force_n_ = 0.0;
  TaskProgress progress_;
};

}  // namespace

std::unique_ptr<Task> make_unplug_task(const ParameterMap& parameters) {
  return std::make_unique<UnplugTask>(parameters);
}

}  // namespace ilosa::tasks
