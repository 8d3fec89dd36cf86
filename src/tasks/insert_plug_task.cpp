#include "tasks/insert_plug_task.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "tasks/seeded_random.hpp"
#include "tasks/start_pose.hpp"

namespace ilosa::tasks {
namespace {

const Eigen::Quaterniond kToolDown(0.0, 1.0, 0.0, 0.0);  // TCP z axis (the plug's) along −z
constexpr double kPauseS = 1.0;  // above the hole, before going down (the hand settles)
constexpr double kRestSpeedMps = 0.01;

PlugSocketContact socket_of(const TaskParameters& p) {
  PlugSocketContact s;
  s.hole_xy_m = Eigen::Vector2d(p.get("hole_x_m"), p.get("hole_y_m"));
  s.face_z_m = p.get("face_z_m");
  s.depth_m = p.get("depth_m");
  s.tolerance_m = p.get("tolerance_m");
  s.tip_offset_m = p.get("tip_offset_m");
  s.insertion_force_n = p.get("insertion_force_n");
  s.wall_friction = p.get("wall_friction");
  s.block_half_size_m = p.get("block_half_size_m");
  // The detent sits in the middle of the hole: 20 % to 60 % of the depth.
  s.detent_start_m = 0.2 * s.depth_m;
  s.detent_width_m = 0.4 * s.depth_m;
  return s;
}

}  // namespace

std::vector<ParameterSpec> InsertPlugTask::parameter_specs() {
  return {
      {"hole_x_m", 0.45, 0.25, 0.75, "hole axis x in the base frame"},
      {"hole_y_m", 0.0, -0.4, 0.4, "hole axis y"},
      {"face_z_m", 0.15, 0.02, 0.6, "height of the socket's face"},
      {"tolerance_m", 0.002, 0.0002, 0.01, "lateral clearance of the plug in the hole"},
      {"depth_m", 0.02, 0.005, 0.05, "full insertion depth of the plug's tip"},
      {"insertion_force_n", 10.0, 0.0, 60.0, "peak resistance of the socket's detent"},
      {"tip_offset_m", 0.03, 0.005, 0.1, "plug tip beyond the TCP along the tool axis"},
      {"wall_friction", 0.3, 0.0, 1.5, "Coulomb friction of the plug on the hole's walls"},
      {"approach_height_m", 0.05, 0.01, 0.2, "height of the tip above the face before descent"},
      {"start_offset_x_m", -0.08, -0.3, 0.3, "start TCP x relative to the hole"},
      {"start_offset_y_m", 0.05, -0.3, 0.3, "start TCP y relative to the hole"},
      {"start_height_m", 0.10, 0.02, 0.4, "start height of the tip above the face"},
      {"approach_duration_s", 3.0, 0.5, 20.0, "duration of the intent's approach"},
      {"insertion_duration_s", 2.0, 0.5, 20.0, "duration of the intent's descent into the hole"},
      {"success_depth_margin_m", 0.001, 0.0001, 0.005,
       "seated: the tip's depth within this of the hole's depth (either way)"},
      {"max_axis_angle_rad", 0.087, 0.005, 0.5, "seated: the plug's axis within this of vertical"},
      {"max_contact_force_n", 250.0, 10.0, 1000.0,
       "success needs the socket's force on the plug below this throughout the episode (the "
       "most the controller commands along an axis, 5000 N/m x 0.05 m)"},
      {"block_half_size_m", 0.04, 0.01, 0.2, "the socket block's face: a square of this half side"},
      {"path_variation_m", 0.01, 0.0, 0.05,
       "lateral bend of the demonstrations' approach (index > 0)"},
      {"path_seed", 1, 0, 1e9, "seed of the demonstrations' variations", true},
  };
}

InsertPlugTask::InsertPlugTask(const ParameterMap& parameters)
    : parameters_("insert-plug", parameter_specs(), parameters), socket_(socket_of(parameters_)) {
  require(parameters_.get("start_height_m") >= parameters_.get("approach_height_m"),
          "task 'insert-plug': start_height_m (", parameters_.get("start_height_m"),
          ") must be >= approach_height_m (", parameters_.get("approach_height_m"), ")");
  q_start_rad_ = joint_configuration_for(start_position(), kToolDown);
  goal_W_m_ = tcp_at_depth(socket_.depth_m);
}

Eigen::Vector3d InsertPlugTask::tcp_at_depth(double depth_m) const {
  return Eigen::Vector3d(socket_.hole_xy_m.x(), socket_.hole_xy_m.y(),
                         socket_.face_z_m - depth_m + socket_.tip_offset_m);
}

Eigen::Vector3d InsertPlugTask::start_position() const {
  const TaskParameters& p = parameters_;
  return tcp_at_depth(-p.get("start_height_m")) +
         Eigen::Vector3d(p.get("start_offset_x_m"), p.get("start_offset_y_m"), 0.0);
}

control::SimbodyPandaOptions InsertPlugTask::robot_options() const {
  control::SimbodyPandaOptions options;
  options.q_initial_rad = q_start_rad_;
  return options;
}

void InsertPlugTask::build_scene(control::SimbodyPanda& robot) {
  robot.add_held_sphere(Eigen::Vector3d(0.0, 0.0, socket_.tip_offset_m), 0.005);  // plug tip
  robot.add_scene_force(make_plug_socket_force(socket_));
}

TaskIntent InsertPlugTask::intent(int demonstration_index) const {
  require(demonstration_index >= 0, "task 'insert-plug': demonstration index must be >= 0, got ",
          demonstration_index);
  const TaskParameters& p = parameters_;
  const Eigen::Vector3d start = start_position();
  const Eigen::Vector3d above = tcp_at_depth(-p.get("approach_height_m"));
  Eigen::Vector3d middle = 0.5 * (start + above);
  if (demonstration_index > 0) {
    SeededRandom random = SeededRandom::derived(static_cast<std::uint64_t>(p.get_int("path_seed")),
                                                0x706c7567 /* "plug" */,
                                                static_cast<std::uint64_t>(demonstration_index));
    const double v = p.get("path_variation_m");
    middle += Eigen::Vector3d(v * random.uniform(-1.0, 1.0), v * random.uniform(-1.0, 1.0),
                              0.5 * v * random.uniform(-1.0, 1.0));
  }
  const double approach_s = p.get("approach_duration_s");
  const double insertion_s = p.get("insertion_duration_s");
  TaskIntent intent;
  intent.Q_WE = kToolDown;
  intent.gripper_width_m = 0.01;  // closed on the plug
  intent.path = {{0.0, start},
                 {0.5 * approach_s, middle},
                 {approach_s, above},
                 {approach_s + kPauseS, above},
                 {approach_s + kPauseS + insertion_s, goal_W_m_}};
  intent.goal_W_m = goal_W_m_;
  // The person knows the plug is in when it is seated: they are done (and press the goal
  // button) within half this of the full-depth point, i.e. within the success margin. (5 mm let
  // them label the goal and stop pushing 2-5 mm short of full depth, where the task fails.)
  intent.goal_tolerance_m = 2.0 * p.get("success_depth_margin_m");
  // The insertion force is needed in the hole, not on the face beside it: a chain of spheres of
  // radius clearance + 1 mm along the axis, from the face to full depth (spaced one radius apart,
  // so they cover the hole's width, 0.87 radius, between centres). A plug resting on the face
  // off the hole is then outside: the person pushes it towards the hole along the path instead
  // of pressing it down onto the face. (One sphere of radius depth/2 + 5 mm reached 15 mm off
  // the axis at the face.)
  const double radius_m = socket_.tolerance_m + 0.001;
  const int spheres = static_cast<int>(std::ceil(socket_.depth_m / radius_m)) + 1;
  for (int k = 0; k < spheres; ++k) {
    ForceRegion push;
    push.center_W_m = tcp_at_depth(std::min(k * radius_m, socket_.depth_m));
    push.radius_m = radius_m;
    push.direction_W = -Eigen::Vector3d::UnitZ();
    push.force_n = 1.5 * socket_.insertion_force_n + 5.0;
    intent.force_regions.push_back(push);
  }
  intent.validate(name());
  return intent;
}

void InsertPlugTask::reset(control::SimbodyPanda& robot) {
  robot.set_joint_state(q_start_rad_, control::Vector7d::Zero());
  robot.set_mode(control::ControlMode::kImpedance);
  control::ImpedanceCommand hold;
  hold.p_WD = robot.state().p_WE_m;
  hold.Q_WD = robot.state().Q_WE;
  robot.set_command(hold);
  robot.set_gripper_width(0.01);
  episode_start_s_ = robot.state().time_s;
  progress_ = TaskProgress{};
  progress_.goal_error_m = (robot.state().p_WE_m - goal_W_m_).norm();
  max_face_force_n_ = max_wall_force_n_ = max_axial_force_n_ = 0.0;
  max_depth_m_ = 0.0;
  max_contact_force_n_ = 0.0;
  inserted_at_s_ = -1.0;
}

void InsertPlugTask::observe(const control::RobotState& state, control::SimbodyPanda& /*robot*/) {
  const double t = state.time_s - episode_start_s_;
  control::BodyKinematics tcp;
  tcp.X_WB.translation() = state.p_WE_m;
  tcp.X_WB.linear() = state.Q_WE.toRotationMatrix();
  tcp.V_WB = state.V_WE;
  const PlugContact c = evaluate_plug_contact(socket_, tcp);
  max_face_force_n_ = std::max(max_face_force_n_, c.face_force_n);
  max_wall_force_n_ = std::max(max_wall_force_n_, c.wall_force_n);
  max_axial_force_n_ = std::max(max_axial_force_n_, std::abs(c.axial_force_n));
  max_depth_m_ = std::max(max_depth_m_, c.depth_m);
  max_contact_force_n_ = std::max(max_contact_force_n_, c.total_force_W().norm());
  // Success means seated: the tip at the hole's depth (within the margin, either way: a plug
  // pressed or bounced past the bottom is not seated), the axis upright, at rest, and the
  // socket never pushing harder than a Panda insertion can (a plug thrown in fails).
  const double axis_angle = std::acos(std::clamp(-tcp.X_WB.linear()(2, 2), -1.0, 1.0));
  const bool at_depth = c.in_hole && std::abs(c.depth_m - socket_.depth_m) <=
                                         parameters_.get("success_depth_margin_m");
  const bool inserted = at_depth && axis_angle <= parameters_.get("max_axis_angle_rad");
  if (inserted && inserted_at_s_ < 0.0) inserted_at_s_ = t;
  const bool at_rest = state.V_WE.head<3>().norm() < kRestSpeedMps;
  progress_.time_s = t;
  progress_.success =
      inserted && at_rest && max_contact_force_n_ <= parameters_.get("max_contact_force_n");
  progress_.done = progress_.success;
  progress_.goal_error_m = (state.p_WE_m - goal_W_m_).norm();
  progress_.contact_force_W_n = c.total_force_W();
  std::map<std::string, double>& m = progress_.metrics;
  m["depth_m"] = c.depth_m;
  m["max_depth_m"] = max_depth_m_;
  m["lateral_offset_m"] = c.lateral_offset_m;
  m["in_hole"] = c.in_hole ? 1.0 : 0.0;
  m["on_face"] = c.on_face ? 1.0 : 0.0;
  m["inserted"] = inserted ? 1.0 : 0.0;
  m["inserted_at_s"] = inserted_at_s_;
  m["max_face_force_n"] = max_face_force_n_;
  m["max_wall_force_n"] = max_wall_force_n_;
  m["max_axial_force_n"] = max_axial_force_n_;
  m["max_contact_force_n"] = max_contact_force_n_;
  m["axis_angle_rad"] = axis_angle;
  m["on_side"] = c.on_side ? 1.0 : 0.0;
}

TaskProgress InsertPlugTask::progress() const { return progress_; }

std::unique_ptr<Task> make_insert_plug_task(const ParameterMap& parameters) {
  return std::make_unique<InsertPlugTask>(parameters);
}

}  // namespace ilosa::tasks
