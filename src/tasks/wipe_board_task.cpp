#include "tasks/wipe_board_task.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "control/panda_parameters.hpp"
#include "control/table.hpp"
#include "tasks/seeded_random.hpp"
#include "tasks/start_pose.hpp"

namespace ilosa::tasks {
namespace {

constexpr double kTwoPi = 2 * kPi;
constexpr int kWaypointsPerLoop = 36;
/// The intent goes on 40° past its last turn (4 waypoints).
constexpr int kOvershootWaypoints = 4;
/// The hand keeps this much clear of the obstacle in the obstacle variant's intent.
constexpr double kObstacleMarginM = 0.005;

/// A sphere of the arm rigidly on the TCP, with the tool pointing down: its centre `height_m`
/// above the TCP and `lateral_m` off the TCP's axis.
struct HandSphere {
  double height_m = 0.0;
  double lateral_m = 0.0;
  double radius_m = 0.0;
};

/// The hand's spheres of the table (on link 7, whose z axis is the TCP's) and the pad's.
std::vector<HandSphere> spheres_on_the_hand(const SpongeBoardContact& contact) {
  const control::PandaParameters& p = control::panda_parameters();
  std::vector<HandSphere> out;
  for (const control::CollisionSphere& s : control::panda_collision_spheres()) {
    if (s.link != control::kNumJoints) continue;
    out.push_back(
        {p.flange_offset_m + p.tcp_offset_m - s.p_L_m.z(), s.p_L_m.head<2>().norm(), s.radius_m});
  }
  out.push_back({-contact.pad_offset_m, 0.0, contact.pad_radius_m});
  return out;
}
/// The shelf's thickness above its underside.
constexpr double kObstacleThicknessM = 0.05;
const Eigen::Quaterniond kToolDown(0.0, 1.0, 0.0, 0.0);  // TCP z axis along −z of W

WipeLoopTracker::Options tracker_options(const TaskParameters& p) {
  WipeLoopTracker::Options o;
  o.area.center_xy_m = Eigen::Vector2d(p.get("board_center_x_m"), p.get("board_center_y_m"));
  o.area.half_size_m = Eigen::Vector2d(p.get("area_half_size_x_m"), p.get("area_half_size_y_m"));
  o.area.cell_size_m = p.get("cell_size_m");
  o.min_force_n = p.get("min_force_n");
  o.pad_radius_m = p.get("pad_radius_m");
  return o;
}

SpongeBoardContact contact_of(const TaskParameters& p) {
  SpongeBoardContact c;
  c.board_center_xy_m = Eigen::Vector2d(p.get("board_center_x_m"), p.get("board_center_y_m"));
  c.board_half_size_m = Eigen::Vector2d(p.get("board_half_size_x_m"), p.get("board_half_size_y_m"));
  c.surface_z_m = p.get("board_surface_z_m");
  c.pad_offset_m = p.get("pad_offset_m");
  c.pad_radius_m = p.get("pad_radius_m");
  c.stiffness_n_per_m = p.get("sponge_stiffness_n_per_m");
  c.damping_ns_per_m = p.get("sponge_damping_ns_per_m");
  c.friction_coefficient = p.get("friction_coefficient");
  return c;
}

/// Pad centres along one ellipse (for the coverage check).
std::vector<Eigen::Vector3d> ellipse(const Eigen::Vector2d& center, const Eigen::Vector2d& axes,
                                     int points) {
  std::vector<Eigen::Vector3d> out;
  for (int j = 0; j < points; ++j) {
    const double phase = kTwoPi * j / points;
    out.emplace_back(center.x() + axes.x() * std::cos(phase),
                     center.y() + axes.y() * std::sin(phase), 0.0);
  }
  return out;
}

}  // namespace

std::vector<ParameterSpec> WipeBoardTask::parameter_specs() {
  return {
      {"board_center_x_m", 0.45, 0.25, 0.75, "board (and target area) centre x in the base frame"},
      {"board_center_y_m", 0.0, -0.4, 0.4, "board (and target area) centre y"},
      {"board_surface_z_m", 0.25, 0.02, 0.6, "height of the board's surface"},
      {"board_half_size_x_m", 0.2, 0.05, 0.5, "half extent of the board along x"},
      {"board_half_size_y_m", 0.15, 0.05, 0.5, "half extent of the board along y"},
      {"area_half_size_x_m", 0.06, 0.01, 0.2, "half extent of the target area along x"},
      {"area_half_size_y_m", 0.03, 0.01, 0.2, "half extent of the target area along y"},
      {"cell_size_m", 0.02, 0.005, 0.1, "side of the square cells of the target area"},
      {"min_force_n", 5.0, 0.5, 50.0, "normal force a cell must see to count as wiped (F_min)"},
      {"press_force_n", 12.0, 0.5, 60.0, "downward force the intent asks for on the board"},
      {"loops", 5, 1, 20, "wiped loops needed for success", true},
      {"loop_period_s", 4.0, 1.0, 20.0, "duration of one loop of the intent"},
      {"loop_semi_axis_x_m", 0.045, 0.005, 0.2, "semi-axis along x of the intent's ellipse"},
      {"loop_semi_axis_y_m", 0.018, 0.005, 0.2, "semi-axis along y of the intent's ellipse"},
      {"approach_height_m", 0.05, 0.01, 0.2, "start height of the TCP above the pressing height"},
      {"approach_duration_s", 1.5, 0.5, 10.0, "duration of the intent's descent to the board"},
      {"pad_radius_m", 0.03, 0.005, 0.1,
       "radius of the sponge's wiping face (a 6 cm round sponge)"},
      {"pad_offset_m", 0.02, 0.0, 0.1, "sponge face beyond the TCP along the tool axis"},
      {"sponge_stiffness_n_per_m", 5000.0, 500.0, 50000.0, "compression stiffness of the sponge"},
      {"sponge_damping_ns_per_m", 100.0, 0.0, 1000.0, "compression damping of the sponge"},
      {"friction_coefficient", 0.3, 0.0, 1.5, "Coulomb friction of the sponge on the board"},
      {"max_contact_force_n", 250.0, 10.0, 1000.0,
       "success needs the board's and the shelf's force on the hand below this throughout the "
       "episode (the most the controller commands along an axis, 5000 N/m x 0.05 m)"},
      {"obstacle", 0, 0, 1, "1 adds the shelf above the board's far (+y) side", true},
      {"obstacle_offset_y_m", 0.115, 0.01, 0.5,
       "distance from the area's centre to the shelf's near edge along +y"},
      {"obstacle_clearance_m", 0.05, 0.02, 0.3, "height of the shelf's underside above the board"},
      {"path_variation", 0.08, 0.0, 0.3,
       "relative variation of the demonstrations' ellipses (index > 0)"},
      {"path_seed", 1, 0, 1e9, "seed of the demonstrations' variations", true},
  };
}

WipeBoardTask::WipeBoardTask(const ParameterMap& parameters)
    : parameters_("wipe-board", parameter_specs(), parameters),
      contact_(contact_of(parameters_)),
      tracker_(tracker_options(parameters_)) {
  const TaskParameters& p = parameters_;
  const std::string who = "task 'wipe-board': ";
  require(p.get("press_force_n") >= p.get("min_force_n"), who, "press_force_n (",
          p.get("press_force_n"), ") must be >= min_force_n (", p.get("min_force_n"), ")");
  const WipeArea& area = tracker_.options().area;
  require(area.half_size_m.x() + contact_.pad_radius_m <= contact_.board_half_size_m.x() &&
              area.half_size_m.y() + contact_.pad_radius_m <= contact_.board_half_size_m.y(),
          who, "the target area (half sizes ", area.half_size_m.x(), ", ", area.half_size_m.y(),
          " m) and the pad must fit on the board (half sizes ", contact_.board_half_size_m.x(),
          ", ", contact_.board_half_size_m.y(), " m)");
  semi_axes_m_ = Eigen::Vector2d(p.get("loop_semi_axis_x_m"), p.get("loop_semi_axis_y_m"));
  require(semi_axes_m_.x() <= contact_.board_half_size_m.x() - contact_.pad_radius_m &&
              semi_axes_m_.y() <= contact_.board_half_size_m.y() - contact_.pad_radius_m,
          who, "the loop (semi-axes ", semi_axes_m_.x(), ", ", semi_axes_m_.y(),
          " m) must keep the pad on the board");

  obstacle_enabled_ = p.get_int("obstacle") == 1;
  const double y_edge = contact_.board_center_xy_m.y() + contact_.board_half_size_m.y();
  const double y_near = area.center_xy_m.y() + p.get("obstacle_offset_y_m");
  obstacle_.min_W_m =
      Eigen::Vector3d(contact_.board_center_xy_m.x() - contact_.board_half_size_m.x(), y_near,
                      contact_.surface_z_m + p.get("obstacle_clearance_m"));
  obstacle_.max_W_m =
      Eigen::Vector3d(contact_.board_center_xy_m.x() + contact_.board_half_size_m.x(),
                      std::max(y_edge, y_near + 0.01), obstacle_.min_W_m.z() + kObstacleThicknessM);
  if (obstacle_enabled_) {
    // How far the hand and the pad reach beyond the TCP's axis at the shelf's underside while
    // pressing.
    const double tcp_z = tcp_height_pressing(p.get("press_force_n"));
    double reach = 0.0;
    for (const HandSphere& s : spheres_on_the_hand(contact_)) {
      const double below = obstacle_.min_W_m.z() - (tcp_z + s.height_m);
      if (below >= s.radius_m) continue;
      const double r = s.radius_m;
      reach = std::max(reach, s.lateral_m + (below <= 0.0 ? r : std::sqrt(r * r - below * below)));
    }
    if (reach > 0.0) {
      const double y_max = y_near - reach - kObstacleMarginM - area.center_xy_m.y();
      require(y_max > 0.0, who,
              "the obstacle at obstacle_offset_y_m = ", p.get("obstacle_offset_y_m"),
              " m leaves no room for a loop (the hand reaches ", reach, " m beyond the TCP)");
      semi_axes_m_.y() = std::min(semi_axes_m_.y(), y_max);
    }
  }
  const int covered = cells_covered_by_path(area, ellipse(area.center_xy_m, semi_axes_m_, 720),
                                            contact_.pad_radius_m);
  require(covered == area.cell_count(), who, "the loop (semi-axes ", semi_axes_m_.x(), ", ",
          semi_axes_m_.y(), " m) with a pad of radius ", contact_.pad_radius_m, " m wipes only ",
          covered, " of the area's ", area.cell_count(),
          " cells; enlarge the loop or the pad, or shrink the area");
  q_start_rad_ = joint_configuration_for(start_position(), kToolDown);
  goal_W_m_ = intent(0).goal_W_m;
}

double WipeBoardTask::tcp_height_pressing(double force_n) const {
  return contact_.surface_z_m + contact_.pad_offset_m - force_n / contact_.stiffness_n_per_m;
}

Eigen::Vector3d WipeBoardTask::start_position() const {
  const Eigen::Vector2d& c = tracker_.options().area.center_xy_m;
  return Eigen::Vector3d(
      c.x() + semi_axes_m_.x(), c.y(),
      tcp_height_pressing(parameters_.get("press_force_n")) + parameters_.get("approach_height_m"));
}

control::SimbodyPandaOptions WipeBoardTask::robot_options() const {
  control::SimbodyPandaOptions options;
  options.q_initial_rad = q_start_rad_;
  return options;
}

void WipeBoardTask::build_scene(control::SimbodyPanda& robot) {
  robot.add_scene_force(make_pad_contact_force(contact_));
  // The pad's bounding sphere: what the gripper holds collides with the obstacle and the table.
  robot.add_held_sphere(Eigen::Vector3d(0.0, 0.0, contact_.pad_offset_m), contact_.pad_radius_m);
  obstacle_index_ = obstacle_enabled_ ? robot.add_obstacle_box(obstacle_) : -1;
}

TaskIntent WipeBoardTask::intent(int demonstration_index) const {
  require(demonstration_index >= 0, "task 'wipe-board': demonstration index must be >= 0, got ",
          demonstration_index);
  const TaskParameters& p = parameters_;
  Eigen::Vector2d center = tracker_.options().area.center_xy_m;
  Eigen::Vector2d axes = semi_axes_m_;
  double period = p.get("loop_period_s");
  if (demonstration_index > 0) {
    SeededRandom random = SeededRandom::derived(static_cast<std::uint64_t>(p.get_int("path_seed")),
                                                0x77697065 /* "wipe" */,
                                                static_cast<std::uint64_t>(demonstration_index));
    const double v = p.get("path_variation");
    axes.x() *= 1.0 + v * random.uniform(-1.0, 1.0);
    axes.y() *= 1.0 + v * random.uniform(-1.0, 1.0);
    center.x() += 0.25 * v * axes.x() * random.uniform(-1.0, 1.0);
    center.y() += 0.25 * v * axes.y() * random.uniform(-1.0, 1.0);
    period *= 1.0 + v * random.uniform(-1.0, 1.0);
  }
  const double z = tcp_height_pressing(p.get("press_force_n"));
  const int loops = p.get_int("loops");
  const double approach_s = p.get("approach_duration_s");
  TaskIntent intent;
  intent.Q_WE = kToolDown;
  intent.loops = loops;
  intent.gripper_width_m = 0.02;  // closed on the sponge
  intent.path.push_back({0.0, start_position()});
  // The loops, then kOvershootWaypoints more: a path that stopped exactly where the last turn
  // closes would leave that turn to the robot's lag (a loop counts once the phase has turned).
  const int waypoints = loops * kWaypointsPerLoop + kOvershootWaypoints;
  for (int w = 0; w <= waypoints; ++w) {
    const double phase = kTwoPi * w / kWaypointsPerLoop;
    intent.path.push_back({approach_s + period * w / kWaypointsPerLoop,
                           Eigen::Vector3d(center.x() + axes.x() * std::cos(phase),
                                           center.y() + axes.y() * std::sin(phase), z)});
  }
  const Eigen::Vector3d end = intent.path.back().p_WE_m;
  intent.goal_W_m = end;
  intent.goal_tolerance_m = 0.02;
  ForceRegion press;
  press.center_W_m = Eigen::Vector3d(center.x(), center.y(), z);
  press.radius_m = axes.maxCoeff() + contact_.pad_radius_m;
  press.direction_W = -Eigen::Vector3d::UnitZ();
  press.force_n = p.get("press_force_n");
  intent.force_regions.push_back(press);
  intent.validate(name());
  return intent;
}

void WipeBoardTask::reset(control::SimbodyPanda& robot) {
  robot.set_joint_state(q_start_rad_, control::Vector7d::Zero());
  robot.set_mode(control::ControlMode::kImpedance);
  control::ImpedanceCommand hold;
  hold.p_WD = robot.state().p_WE_m;
  hold.Q_WD = robot.state().Q_WE;
  robot.set_command(hold);
  robot.set_gripper_width(0.02);
  tracker_.reset();
  episode_start_s_ = robot.state().time_s;
  progress_ = TaskProgress{};
  progress_.goal_error_m = (robot.state().p_WE_m - goal_W_m_).norm();
  obstacle_contact_s_ = obstacle_max_force_n_ = max_normal_force_n_ = max_contact_force_n_ = 0.0;
  obstacle_hits_ = 0;
  obstacle_touching_ = false;
  last_observe_s_ = -1.0;
}

void WipeBoardTask::observe(const control::RobotState& state, control::SimbodyPanda& robot) {
  const double t = state.time_s - episode_start_s_;
  control::BodyKinematics tcp;
  tcp.X_WB.translation() = state.p_WE_m;
  tcp.X_WB.linear() = state.Q_WE.toRotationMatrix();
  tcp.V_WB = state.V_WE;
  const PadContact pad = evaluate_pad_contact(contact_, tcp);
  tracker_.add(t, state.p_WE_m, pad);
  max_normal_force_n_ = std::max(max_normal_force_n_, pad.normal_force_n);
  Eigen::Vector3d force = pad.f_W;
  if (obstacle_index_ >= 0) {
    const Eigen::Vector3d hit = robot.obstacle_force_W(obstacle_index_);
    const bool touching = !hit.isZero();
    if (touching) {
      if (last_observe_s_ >= 0.0) obstacle_contact_s_ += t - last_observe_s_;
      if (!obstacle_touching_) ++obstacle_hits_;
      obstacle_max_force_n_ = std::max(obstacle_max_force_n_, hit.norm());
      force += hit;
    }
    obstacle_touching_ = touching;
  }
  last_observe_s_ = t;
  max_contact_force_n_ = std::max(max_contact_force_n_, force.norm());

  const int loops = parameters_.get_int("loops");
  progress_.time_s = t;
  progress_.contact_force_W_n = force;
  // Wiped, and never pressed harder than a Panda can (a loop wiped with a force the controller
  // cannot command, or a hit on the shelf beyond it, is not a wipe the robot did).
  progress_.success = tracker_.wiped_loops() >= loops &&
                      max_contact_force_n_ <= parameters_.get("max_contact_force_n");
  progress_.done = progress_.success;
  progress_.goal_error_m = (state.p_WE_m - goal_W_m_).norm();
  std::map<std::string, double>& m = progress_.metrics;
  m.clear();
  const std::vector<WipeLoop>& done = tracker_.loops();
  m["loops_completed"] = tracker_.task_loops();
  m["turns_about_centre"] = static_cast<double>(done.size());
  m["loops_wiped"] = tracker_.wiped_loops();
  m["consistency_m"] = tracker_.consistency_m();
  m["current_loop_coverage"] = tracker_.current_coverage();
  m["normal_force_n"] = pad.normal_force_n;
  m["max_normal_force_n"] = max_normal_force_n_;
  m["obstacle_hit"] = obstacle_hits_ > 0 ? 1.0 : 0.0;
  m["obstacle_hits"] = obstacle_hits_;
  m["obstacle_contact_s"] = obstacle_contact_s_;
  m["obstacle_max_force_n"] = obstacle_max_force_n_;
  m["max_contact_force_n"] = max_contact_force_n_;
  for (std::size_t k = 0; k < done.size(); ++k) {
    const std::string prefix = "loop_" + std::to_string(k) + "_";
    m[prefix + "start_s"] = done[k].start_s;
    m[prefix + "end_s"] = done[k].end_s;
    m[prefix + "coverage"] = static_cast<double>(done[k].cells_wiped) / done[k].cells_total;
    m[prefix + "mean_normal_force_n"] = done[k].mean_normal_force_n;
    m[prefix + "pressing_fraction"] = done[k].pressing_fraction;
    m[prefix + "task_loop"] = done[k].task_loop ? 1.0 : 0.0;
    m[prefix + "wiped"] = done[k].wiped ? 1.0 : 0.0;
  }
}

TaskProgress WipeBoardTask::progress() const { return progress_; }

std::unique_ptr<Task> make_wipe_board_task(const ParameterMap& parameters) {
  return std::make_unique<WipeBoardTask>(parameters);
}

}  // namespace ilosa::tasks
