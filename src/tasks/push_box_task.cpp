#include "tasks/push_box_task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "tasks/seeded_random.hpp"
#include "tasks/start_pose.hpp"

namespace ilosa::tasks {
namespace {

std::vector<ParameterSpec> push_box_specs() {
  return {
      {"table_z_m", 0.1, 0.0, 0.4, "height of the table surface in W (m)"},
      {"box_half_size_m", 0.05, 0.02, 0.1, "half the edge of the cubic box (m)"},
      {"box_mass_kg", 1.0, 0.1, 5.0, "mass of the box (kg)"},
      {"box_friction", 0.4, 0.0, 1.0,
       "dynamic friction box–table (static is 0.1 more, Stribeck in between)"},
      {"box_x_m", 0.5, 0.3, 0.7, "start of the box centre in W, x (m)"},
      {"box_y_m", -0.1, -0.4, 0.4, "start of the box centre, y (m)"},
      {"push_distance_m", 0.25, 0.05, 0.5, "the goal is this far along +y from the start (m)"},
      {"goal_tolerance_m", 0.03, 0.005, 0.2, "success radius of the box centre (m)"},
      {"approach_gap_m", 0.03, 0.0, 0.2, "start gap between the pusher and the box face (m)"},
      {"pusher_radius_m", 0.015, 0.005, 0.05, "radius of the pusher's contact sphere (m)"},
      {"pusher_offset_m", 0.07, 0.0, 0.2,
       "the pusher's centre beyond the TCP along the tool axis: a push stick held in the "
       "gripper (m); 0 pushes with the fingertips"},
      {"pusher_stiffness_n_per_m", 2e4, 1e3, 1e5, "pusher–box contact spring (N/m)"},
      {"pusher_friction", 0.2, 0.0, 1.0, "pusher–box friction coefficient"},
      {"remove_box_at_s", -1.0, -1.0, 600.0,
       "episode time at which the box is taken away (s); negative: never"},
      {"remove_box_at_progress", -1.0, -1.0, 1.0,
       "the box is taken away once it has travelled this fraction of push_distance_m (while "
       "robot and box move); negative: never"},
      {"duration_s", 6.0, 1.0, 60.0, "duration of the intended motion (s)"},
      {"path_variation_m", 0.005, 0.0, 0.05,
       "demonstrations 1, 2, …: the pusher touches the box up to this far off centre (m)"},
      {"variation_seed", 1.0, 0.0, 1e9, "seed of the demonstrations' path variation", true},
  };
}

/// What the pusher force shares with the task.
struct PusherState {
  bool enabled = true;
  Eigen::Vector3d force_on_hand_W = Eigen::Vector3d::Zero();
};

/// Sphere (centre c, radius r) against a box (pose X_WB, half-sizes h): the penetration depth
/// and the unit normal from the box to the sphere, or depth ≤ 0 if apart.
struct SphereBoxContact {
  double depth_m = 0.0;
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  // on the box surface
};

SphereBoxContact sphere_box(const Eigen::Vector3d& c_W, double r, const Eigen::Isometry3d& X_WB,
                            const Eigen::Vector3d& h) {
  SphereBoxContact out;
  const Eigen::Vector3d c_B = X_WB.inverse() * c_W;
  const Eigen::Vector3d q_B = c_B.cwiseMax(-h).cwiseMin(h);
  const Eigen::Vector3d d_B = c_B - q_B;
  Eigen::Vector3d n_B;
  if (d_B.norm() > 1e-12) {  // centre outside the box
    out.depth_m = r - d_B.norm();
    n_B = d_B.normalized();
    out.point_W = X_WB * q_B;
  } else {  // centre inside: out through the nearest face
    const Eigen::Vector3d to_face = h - c_B.cwiseAbs();
    int axis = 0;
    to_face.minCoeff(&axis);
    n_B = Eigen::Vector3d::Zero();
    n_B[axis] = c_B[axis] >= 0.0 ? 1.0 : -1.0;
    out.depth_m = r + to_face[axis];
    Eigen::Vector3d p_B = c_B;
    p_B[axis] = n_B[axis] * h[axis];
    out.point_W = X_WB * p_B;
  }
  out.normal_W = X_WB.linear() * n_B;
  return out;
}

constexpr double kRestSpeedMps = 0.02;
/// Success: the box's centre within this of its resting height on the table (m) and its axis
/// within this of vertical (rad).
constexpr double kOnTableToleranceM = 0.005;
constexpr double kUprightToleranceRad = 0.1;
/// Regularisation of the pusher's Coulomb friction: full friction above this slip speed (m/s).
constexpr double kFrictionSlipMps = 0.01;
/// The pusher's damping reaches its full value at this compression (m).
constexpr double kDampingRampM = 0.001;

class PushBoxTask final : public Task {
 public:
  explicit PushBoxTask(const ParameterMap& given)
      : parameters_("push-box", push_box_specs(), given), pusher_(std::make_shared<PusherState>()) {
    const TaskParameters& p = parameters_;
    half_ = p.get("box_half_size_m");
    const double z = p.get("table_z_m") + half_;
    box_start_W_ = Eigen::Vector3d(p.get("box_x_m"), p.get("box_y_m"), z);
    // The pusher hangs below the TCP along the tool axis (pointing down) and pushes at the
    // box's mid-height; the TCP path is the pusher's, raised by the offset.
    const Eigen::Vector3d up(0, 0, p.get("pusher_offset_m"));
    goal_W_ = box_start_W_ + Eigen::Vector3d(0, p.get("push_distance_m"), 0);
    const double contact_offset = half_ + p.get("pusher_radius_m");
    tcp_start_W_ =
        box_start_W_ - Eigen::Vector3d(0, contact_offset + p.get("approach_gap_m"), 0) + up;
    tcp_end_W_ = goal_W_ - Eigen::Vector3d(0, contact_offset, 0) + up;
    // Far along +x on the table: beyond the Panda's 0.855 m reach.
    box_parked_W_ = Eigen::Vector3d(1.8, box_start_W_.y(), z);
    q_start_ = joint_configuration_for(tcp_start_W_, Q_WE_);
  }

  std::string name() const override { return "push-box"; }
  const TaskParameters& parameters() const override { return parameters_; }

  control::SimbodyPandaOptions robot_options() const override {
    control::SimbodyPandaOptions options;
    options.q_initial_rad = q_start_;
    // Brick on a half-space at the default 1e5 Pa and the pusher spring on a ≥ 0.1 kg box
    // (ω ≤ 450 rad/s) are stable at one 1 ms step; a lighter box or stiffer pusher is not.
    // The arm's spheres on the box (an obstacle box's 1e5 N/m) too.
    const double m = parameters_.get("box_mass_kg");
    const double k = std::max(parameters_.get("pusher_stiffness_n_per_m"),
                              control::ObstacleBox{}.stiffness_n_per_m);
    const double omega = std::sqrt(k / m);
    options.substeps = std::max(1, static_cast<int>(std::ceil(omega * 1e-3 / 0.5)));
    options.gripper_width_initial_m = 0.0;
    // The robot stands at the table: its links and the pusher stop on the table's surface.
    options.table.z_m = parameters_.get("table_z_m");
    return options;
  }

  void build_scene(control::SimbodyPanda& robot) override {
    const TaskParameters& p = parameters_;
    control::ContactMaterialSpec table;
    table.static_friction = p.get("box_friction") + 0.1;
    table.dynamic_friction = p.get("box_friction");
    robot.add_half_space(Eigen::Vector3d(0, 0, p.get("table_z_m")), Eigen::Vector3d::UnitZ(),
                         table);
    control::BodySpec box;
    box.name = "box";
    box.mass_kg = p.get("box_mass_kg");
    box.I_com_kgm2 = Eigen::Matrix3d::Identity() * box.mass_kg * (2.0 / 3.0) * half_ * half_;
    box.X_WB.translation() = box_start_W_;
    control::ContactShape brick;
    brick.kind = control::ShapeKind::kBrick;
    brick.size_m = Eigen::Vector3d::Constant(half_);
    brick.material = table;
    box.shapes.push_back(brick);
    box_ = robot.add_body(box);
    // Every sphere of the arm and of what it holds collides with the box (as with the table),
    // the hand's housing included: the pusher is not all of the robot that can touch it.
    control::ObstacleBox solid;
    solid.min_W_m = -Eigen::Vector3d::Constant(half_);
    solid.max_W_m = Eigen::Vector3d::Constant(half_);
    arm_box_ = robot.add_body_box(box_, solid);
    // The table stops the pusher as it stops the fingertips.
    const Eigen::Vector3d p_pusher_E(0, 0, p.get("pusher_offset_m"));
    robot.add_held_sphere(p_pusher_E, p.get("pusher_radius_m"), /*collides_with_boxes=*/false);

    const control::BodyId id = box_;
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(half_);
    const double r = p.get("pusher_radius_m");
    const double k = p.get("pusher_stiffness_n_per_m");
    const double mu = p.get("pusher_friction");
    // Critical damping of the box on the contact spring (half of it: a soft, lossy push).
    const double c = std::sqrt(k * box.mass_kg);
    std::shared_ptr<PusherState> pusher = pusher_;
    robot.add_scene_force([=](control::ForceContext& context) {
      pusher->force_on_hand_W.setZero();
      if (!pusher->enabled) return;
      const control::BodyKinematics hand = context.body(control::kHand);
      const control::BodyKinematics body = context.body(id);
      const Eigen::Vector3d p_pusher_W = hand.X_WB * p_pusher_E;
      const SphereBoxContact contact = sphere_box(p_pusher_W, r, body.X_WB, h);
      if (contact.depth_m <= 0.0) return;
      const Eigen::Vector3d& n = contact.normal_W;
      const Eigen::Vector3d& p_c = contact.point_W;
      // Relative velocity of the hand's contact point against the box's.
      const Eigen::Vector3d v_hand =
          hand.V_WB.head<3>() + hand.V_WB.tail<3>().cross(p_c - hand.X_WB.translation());
      const Eigen::Vector3d v_box =
          body.V_WB.head<3>() + body.V_WB.tail<3>().cross(p_c - body.X_WB.translation());
      const Eigen::Vector3d v = v_hand - v_box;
      // The damping grows with the compression over the first millimetre: at first touch
      // nothing is compressed yet, and a full damper there is a force step c·v (54 N at the
      // 0.38 m/s a learned approach meets the box with) that no real contact has.
      const double damping = c * std::min(1.0, contact.depth_m / kDampingRampM);
      const double normal = std::max(0.0, k * contact.depth_m - damping * v.dot(n));
      const Eigen::Vector3d v_t = v - v.dot(n) * n;
      const double slip = v_t.norm();
      Eigen::Vector3d f = normal * n;
      if (slip > 1e-12) f -= mu * normal * std::min(1.0, slip / kFrictionSlipMps) * v_t / slip;
      context.apply_force(control::kHand, p_c, f);
      context.apply_force(id, p_c, -f);
      pusher->force_on_hand_W = f;
    });
  }

  TaskIntent intent(int demonstration_index) const override {
    require(demonstration_index >= 0, "task 'push-box': demonstration index must be >= 0, got ",
            demonstration_index);
    const double duration = parameters_.get("duration_s");
    // Demonstrations differ where a person's would: where along the face the pusher touches
    // the box and when; every push ends where the box is at the goal.
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    double touch_fraction = 0.2;
    if (demonstration_index > 0) {
      SeededRandom random =
          SeededRandom::derived(static_cast<std::uint64_t>(parameters_.get_int("variation_seed")),
                                static_cast<std::uint64_t>(demonstration_index));
      shift.x() = random.uniform(-1.0, 1.0) * parameters_.get("path_variation_m");
      touch_fraction += random.uniform(-0.05, 0.05);
    }
    const Eigen::Vector3d touch =
        box_start_W_ - Eigen::Vector3d(0, half_ + parameters_.get("pusher_radius_m"), 0) + shift +
        Eigen::Vector3d(0, 0, parameters_.get("pusher_offset_m"));
    TaskIntent intent;
    intent.path = {{0.0, tcp_start_W_}, {touch_fraction * duration, touch}, {duration, tcp_end_W_}};
    intent.Q_WE = Q_WE_;
    intent.goal_W_m = goal_W_;
    intent.goal_tolerance_m = parameters_.get("goal_tolerance_m");
    ForceRegion push;  // along the whole push: friction of the box on the table
    push.center_W_m = 0.5 * (touch + tcp_end_W_);
    push.radius_m = 0.5 * (tcp_end_W_ - touch).norm();
    push.direction_W = Eigen::Vector3d::UnitY();
    push.force_n = (parameters_.get("box_friction") + 0.1) * parameters_.get("box_mass_kg") * 9.81;
    intent.force_regions.push_back(push);
    intent.gripper_width_m = 0.0;
    return intent;
  }

  void reset(control::SimbodyPanda& robot) override {
    robot.set_mode(control::ControlMode::kImpedance);
    control::ImpedanceCommand hold;
    hold.p_WD = tcp_start_W_;
    hold.Q_WD = Q_WE_;
    robot.set_command(hold);
    robot.set_joint_state(q_start_, control::Vector7d::Zero());
    robot.set_gripper_width(0.0);
    control::BodyKinematics start;
    start.X_WB.translation() = box_start_W_;
    robot.set_body(box_, start);
    *pusher_ = PusherState{};
    start_time_s_ = robot.state().time_s;
    removed_ = false;
    contact_loss_at_s_ = speed_at_contact_loss_ = box_speed_at_contact_loss_ = 0.0;
    progress_at_contact_loss_ = 0.0;
    peak_speed_after_loss_ = 0.0;
    overshoot_m_ = 0.0;
    progress_ = TaskProgress{};
    observe(robot.state(), robot);
  }

  void observe(const control::RobotState& state, control::SimbodyPanda& robot) override {
    const TaskParameters& p = parameters_;
    const double t = state.time_s - start_time_s_;
    const double remove_at = p.get("remove_box_at_s");
    const double remove_at_progress = p.get("remove_box_at_progress");
    const bool removal = remove_at >= 0.0 || remove_at_progress >= 0.0;
    const control::BodyKinematics box_now = robot.body(box_);
    const double push_progress =
        (box_now.X_WB.translation() - box_start_W_).head<2>().norm() / p.get("push_distance_m");
    const double speed = state.V_WE.head<3>().norm();
    if (!removed_ && ((remove_at >= 0.0 && t >= remove_at) ||
                      (remove_at_progress >= 0.0 && push_progress >= remove_at_progress))) {
      // What the person saw when taking the box away: how far the push had come, how fast
      // hand and box moved.
      contact_loss_at_s_ = t;
      speed_at_contact_loss_ = speed;
      box_speed_at_contact_loss_ = box_now.V_WB.head<3>().norm();
      progress_at_contact_loss_ = push_progress;
      control::BodyKinematics parked;
      parked.X_WB.translation() = box_parked_W_;
      robot.set_body(box_, parked);
      pusher_->enabled = false;
      removed_ = true;
    }
    if (removed_) peak_speed_after_loss_ = std::max(peak_speed_after_loss_, speed);
    overshoot_m_ = std::max(overshoot_m_, (state.p_WE_m - tcp_end_W_).y());
    const control::BodyKinematics box = robot.body(box_);
    const Eigen::Vector3d p_box = box.X_WB.translation();
    const double tilt_rad =
        std::acos(std::clamp(box.X_WB.linear()(2, 2), -1.0, 1.0));  // box z against W z
    TaskProgress& out = progress_;
    out.time_s = t;
    out.contact_force_W_n = pusher_->force_on_hand_W + robot.body_box_force_W(arm_box_);
    const double tol = p.get("goal_tolerance_m");
    const bool at_rest = speed < kRestSpeedMps;
    if (!removal) {
      out.goal_error_m = (p_box - goal_W_).head<2>().norm();
      // Success means the box stands upright on the table at the goal (a box tipped over or
      // thrown off the table does not count, wherever its centre is).
      const bool on_table =
          std::abs(p_box.z() - (p.get("table_z_m") + half_)) <= kOnTableToleranceM;
      out.success = out.goal_error_m <= tol && tilt_rad <= kUprightToleranceRad && on_table;
      const bool fallen = tilt_rad > 0.5 || p_box.z() < p.get("table_z_m");
      out.done = (out.success && at_rest && box.V_WB.head<3>().norm() < 0.01) || fallen;
    } else {
      out.goal_error_m = (state.p_WE_m - tcp_end_W_).norm();
      out.success = removed_ && at_rest && overshoot_m_ <= tol;
      out.done = removed_ && at_rest && t > contact_loss_at_s_ + 1.0;
    }
    out.metrics["box_removed"] = removed_ ? 1.0 : 0.0;
    out.metrics["box_x_m"] = p_box.x();
    out.metrics["box_y_m"] = p_box.y();
    out.metrics["box_tilt_rad"] = tilt_rad;
    out.metrics["box_travel_m"] = removed_ ? -1.0 : (p_box - box_start_W_).head<2>().norm();
    // Only where contact was lost: a run whose box was never taken away (no removal configured,
    // or a roll-out that ended before the removal time) has no such speed, and a 0 would
    // enter the variant's mean as if the robot had stood still after the loss.
    out.metrics["peak_speed_after_contact_loss_mps"] =
        removed_ ? peak_speed_after_loss_ : std::numeric_limits<double>::quiet_NaN();
    out.metrics["overshoot_m"] = overshoot_m_;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.metrics["contact_loss_at_s"] = removed_ ? contact_loss_at_s_ : nan;
    out.metrics["speed_at_contact_loss_mps"] = removed_ ? speed_at_contact_loss_ : nan;
    out.metrics["box_speed_at_contact_loss_mps"] = removed_ ? box_speed_at_contact_loss_ : nan;
    out.metrics["push_progress_at_contact_loss"] = removed_ ? progress_at_contact_loss_ : nan;
  }

  TaskProgress progress() const override { return progress_; }

 private:
  TaskParameters parameters_;
  std::shared_ptr<PusherState> pusher_;
  const Eigen::Quaterniond Q_WE_{0.0, 1.0, 0.0, 0.0};  // pointing down
  double half_ = 0.0;
  Eigen::Vector3d box_start_W_, goal_W_, tcp_start_W_, tcp_end_W_, box_parked_W_;
  control::Vector7d q_start_;
  control::BodyId box_ = 0;
  int arm_box_ = 0;
  double start_time_s_ = 0.0;
  bool removed_ = false;
  double contact_loss_at_s_ = 0.0;
  double speed_at_contact_loss_ = 0.0;
  double box_speed_at_contact_loss_ = 0.0;
  double progress_at_contact_loss_ = 0.0;
  double peak_speed_after_loss_ = 0.0;
  double overshoot_m_ = 0.0;
  TaskProgress progress_;
};

}  // namespace

std::unique_ptr<Task> make_push_box_task(const ParameterMap& parameters) {
  return std::make_unique<PushBoxTask>(parameters);
}

}  // namespace ilosa::tasks
