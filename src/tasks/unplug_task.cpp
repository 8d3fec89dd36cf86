#include "tasks/unplug_task.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "tasks/seeded_random.hpp"
#include "tasks/start_pose.hpp"
#include "tasks/unplug_socket.hpp"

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
      {"hole_clearance_m", 0.004, 0.0005, 0.02,
       "free play of the plug's tip about the hole's axis; beyond it the hole's wall (m)"},
      {"block_half_size_m", 0.03, 0.01, 0.2,
       "the socket block's face: a square of this half side (m)"},
      {"max_contact_force_n", 100.0, 10.0, 1000.0,
       "success needs the socket's force on the plug below this throughout (N)"},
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

/// What the socket's force shares with the task (the force runs inside the simulator).
struct DetentState {
  DetentLatch latch;  // release time in robot time
  Eigen::Vector3d force_on_plug_W = Eigen::Vector3d::Zero();
  double peak_force_n = 0.0;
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
    socket_.seat_W_m = seat_W_;
    socket_.plug_length_m = p.get("socket_depth_m");
    socket_.hole_clearance_m = p.get("hole_clearance_m");
    socket_.block_half_size_m = p.get("block_half_size_m");
    socket_.release_force_n = p.get("release_force_n");
    socket_.detent_stiffness_n_per_m = p.get("detent_stiffness_n_per_m");
    socket_.lateral_stiffness_n_per_m = p.get("lateral_stiffness_n_per_m");
    socket_.damping_ns_per_m = p.get("socket_damping_ns_per_m");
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
    const UnplugSocket socket = socket_;
    std::shared_ptr<DetentState> detent = detent_;
    robot.add_held_sphere(Eigen::Vector3d(0.0, 0.0, socket.plug_length_m), 0.005);  // plug tip
    robot.add_scene_force([socket, detent](control::ForceContext& context) {
      const UnplugContact c = evaluate_unplug_contact(socket, context.body(control::kHand),
                                                      &detent->latch, context.time_s());
      detent->force_on_plug_W = c.f_W;
      if (c.f_W.isZero()) return;
      detent->peak_force_n = std::max(detent->peak_force_n, c.f_W.norm());
      context.apply_force(control::kHand, c.p_W_tip, c.f_W);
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
    const DetentLatch& latch = detent_->latch;
    if (latch.released) peak_speed_after_release_ = std::max(peak_speed_after_release_, speed);
    control::BodyKinematics tcp;
    tcp.X_WB.translation() = p;
    tcp.X_WB.linear() = state.Q_WE.toRotationMatrix();
    const UnplugContact now = evaluate_unplug_contact(socket_, tcp, nullptr, 0.0);
    // The pull over the whole release, until the plug is clear of the socket: the latch's
    // holding force alone never exceeds the release force, so the robot's pull is its
    // impedance spring along the axis (the controller's clip of the position error applied).
    const double axial = (p - seat_W_).z();
    if (axial < parameters_.get("socket_depth_m")) {
      double pull = latch.released ? 0.0 : latch.peak_pull_force_n;
      if (robot.mode() == control::ControlMode::kImpedance) {
        const control::ImpedanceCommand& command = robot.command();
        const double clip = robot.options().controller.max_position_error_m;
        pull = std::max(pull,
                        command.stiffness(2) * std::clamp(command.p_WD.z() - p.z(), -clip, clip));
      }
      peak_pull_force_n_ = std::max(peak_pull_force_n_, pull);
    }
    TaskProgress& out = progress_;
    out.time_s = state.time_s - start_time_s_;
    out.goal_error_m = (p - goal_W_).norm();
    // Success means the plug was pulled out (released, out of the hole), is at the goal, and
    // the socket never had to push harder than max_contact_force_n.
    out.success = latch.released && !now.in_hole && !now.in_solid &&
                  out.goal_error_m <= parameters_.get("goal_tolerance_m") &&
                  detent_->peak_force_n <= parameters_.get("max_contact_force_n");
    out.done = out.success && speed < kRestSpeedMps;
    out.contact_force_W_n = detent_->force_on_plug_W;
    out.metrics["released"] = latch.released ? 1.0 : 0.0;
    out.metrics["release_time_s"] = latch.released ? latch.release_time_s - start_time_s_ : -1.0;
    out.metrics["peak_pull_force_n"] = peak_pull_force_n_;
    out.metrics["peak_detent_force_n"] = latch.peak_pull_force_n;
    out.metrics["peak_socket_force_n"] = detent_->peak_force_n;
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
  UnplugSocket socket_;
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
