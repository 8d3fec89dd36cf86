#include "tasks/teacher.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "common/errors.hpp"
#include "control/external_forces.hpp"
#include "tasks/demonstration_hand.hpp"

namespace ilosa::tasks {
namespace {

/// Below this TCP speed the person sees the robot as stopped (m/s).
constexpr double kStallSpeedMps = 0.01;
/// A force region's direction is "across the motion" below this |cos| with the path tangent.
constexpr double kAcrossMotionCosine = 0.5;
/// Pressing below this fraction of a region's force is too light; from the firm one on, enough.
constexpr double kLightPressFraction = 0.5;
constexpr double kFirmPressFraction = 0.8;
/// A person pushes the knob further the longer the robot does not give: a push (the stall push,
/// the press on the board) builds up from zero to full deflection over this time, as the hand's
/// pull builds up in a demonstration. (Started at full deflection, Eq. 5 turns the whole push
/// into stiffness where the attractor distance is small, e.g. at the seated plug: 2000 N/m ×
/// 1 cm = 20 N never pulls out a 30 N detent.)
constexpr double kPushBuildUpS = 1.0;
/// A correction of a deviation is a short tap of the knob: every policy tick with input moves the
/// attractor by u·Δ_lim (Eq. 4), so a knob held for a reaction time (15 ticks) would ask for
/// 15 times the correction; a person who has seen that flicks it.
constexpr double kTapS = 0.05;

/// The demonstrating hand on the simulated robot's TCP (shared with the loop that updates its
/// plan).
class HandOnTcp final : public control::TcpWrenchSource {
 public:
  explicit HandOnTcp(std::shared_ptr<DemonstrationHand> hand) : hand_(std::move(hand)) {}
  control::Vector6d wrench(const control::RobotState& state) override {
    return hand_->wrench(state);
  }

 private:
  std::shared_ptr<DemonstrationHand> hand_;
};

/// Whether a region's force acts across the motion there (pressing on a board) rather than
/// along it (pulling, pushing, inserting).
bool across_motion(const ForceRegion& region, const PathPoint& on_path) {
  return std::abs(on_path.tangent_W.dot(region.direction_W)) < kAcrossMotionCosine;
}

/// The time one loop of a periodic path takes (its loops overlap in space).
double loop_window_s(const TaskIntent& intent) { return intent.duration_s() / intent.loops; }
/// On a periodic path the robot's place is searched from this much of a loop behind the progress
/// so far to this much ahead: the robot moves on along the loop, rarely back.
constexpr double kSearchBehindLoops = 0.2;
constexpr double kSearchAheadLoops = 0.6;
/// A periodic path passes its end on every loop: only a pass in the last half loop counts.
constexpr double kLastPassLoops = 0.5;

}  // namespace

ScriptedTeacher::ScriptedTeacher(const Task& task, TeacherProfile profile, std::uint64_t seed)
    : task_(task),
      profile_(std::move(profile)),
      seed_(seed),
      intent_(task.intent(0)),
      random_(SeededRandom::derived(seed, 0)) {
  profile_.validate();
  intent_.validate(task_.name());
}

DemonstrationRecording ScriptedTeacher::demonstrate(control::SimbodyPanda& robot, int index,
                                                    const control::PolicyCallback& observer) {
  const control::RobotState& start = robot.state();
  const double t0 = start.time_s;
  auto hand = std::make_shared<DemonstrationHand>(task_, profile_, seed_, index, start);
  const TaskIntent& intent = hand->intent();

  robot.set_gripper_width(intent.gripper_width_m);
  robot.set_mode(control::ControlMode::kKinesthetic);
  robot.add_tcp_wrench_source(std::make_shared<HandOnTcp>(hand));

  const double policy_s = robot.policy_period_s();
  const int decimation = std::max(1, static_cast<int>(std::lround(kRecordingPeriodS / policy_s)));
  std::vector<control::RobotState> samples;
  long calls = 0;
  auto step = [&](const control::RobotState& state, control::Robot& r) {
    if (observer) observer(state, r);
    if (calls++ % decimation == 0) samples.push_back(state);
    hand->update(state, policy_s);
  };
  // A reflex stops the arm on its brakes: the demonstration ends there, as it would for a
  // person (the caller sees robot.reflex()).
  while (hand->moving(robot.state().time_s) && !robot.reflex()) robot.run(policy_s, step);
  if (intent.loops == 1 && !robot.reflex()) robot.run(DemonstrationHand::hold_s(), step);
  robot.clear_tcp_wrench_sources();
  robot.set_mode(control::ControlMode::kImpedance);
  control::ImpedanceCommand hold;
  hold.p_WD = robot.state().p_WE_m;
  hold.Q_WD = robot.state().Q_WE;
  robot.set_command(hold);

  const Eigen::Index n = static_cast<Eigen::Index>(samples.size());
  DemonstrationRecording out;
  out.time_s.resize(n);
  out.positions_m.resize(n, 3);
  out.orientations.resize(n, 4);
  out.gripper_width_m.resize(n);
  out.joints_rad.resize(n, control::kNumJoints);
  for (Eigen::Index i = 0; i < n; ++i) {
    const control::RobotState& s = samples[static_cast<std::size_t>(i)];
    out.time_s(i) = s.time_s - t0;
    out.positions_m.row(i) = s.p_WE_m.transpose();
    out.orientations.row(i) << s.Q_WE.w(), s.Q_WE.x(), s.Q_WE.y(), s.Q_WE.z();
    out.gripper_width_m(i) = s.gripper_width_m;
    out.joints_rad.row(i) = s.q_rad.transpose();
  }
  return out;
}

void ScriptedTeacher::begin_episode() {
  pending_.clear();
  current_ = TeleopInput{};
  path_time_s_ = 0.0;
  stall_since_s_ = -1.0;
  light_since_s_ = -1.0;
  goal_labelled_on_this_arrival_ = false;
  tap_u_.setZero();
  tap_until_s_ = -1.0;
  watch_until_s_ = -1.0;
  deviated_since_s_ = -1.0;
}

PathPoint ScriptedTeacher::closest_on_path(const Eigen::Vector3d& p) const {
  if (intent_.loops == 1) return intent_.closest_point(p);
  const double loop_s = loop_window_s(intent_);
  return intent_.closest_point(p, path_time_s_ - kSearchBehindLoops * loop_s,
                               path_time_s_ + kSearchAheadLoops * loop_s);
}

bool ScriptedTeacher::at_path_end(const Eigen::Vector3d& p) const {
  const bool in_last_loop =
      intent_.loops == 1 ||
      path_time_s_ >= intent_.duration_s() - kLastPassLoops * loop_window_s(intent_);
  return in_last_loop && (p - intent_.path.back().p_WE_m).norm() < 0.5 * intent_.goal_tolerance_m;
}

bool ScriptedTeacher::deviation_tap(const control::RobotState& state, Eigen::Vector3d& u) {
  // Off the path: push back towards it, when the deviation matters for the task (beyond the
  // profile's tolerance and the task's own goal tolerance: a plug carried to a goal within 3 cm
  // is not steered on a centimetre) and lasts (for the person's patience: the recoil after the
  // plug gives is not fought). A person knows their input arrives late and judges where the
  // robot will be by then (its position plus its velocity times the delay): a robot already
  // moving back onto the path is not pushed on, so person and robot do not oscillate.
  const Eigen::Vector3d anticipated =
      state.p_WE_m + profile_.reaction_delay_s * state.V_WE.head<3>();
  const PathPoint anticipated_closest = closest_on_path(anticipated);
  // The correction is a tap (kTapS), then the person watches what it did before tapping again
  // (the move-and-wait strategy of people operating with a delay, Ferrell 1965): the next
  // decision waits until the robot's answer to the tap's end has been seen (the tap reaches the
  // device one reaction time after the decision, its effect is seen one more after that).
  const Eigen::Vector3d deviation = anticipated_closest.p_W_m - anticipated;
  const double tolerance_m = std::max(profile_.deviation_tolerance_m, intent_.goal_tolerance_m);
  if (deviation.norm() <= tolerance_m) {
    deviated_since_s_ = -1.0;
  } else if (deviated_since_s_ < 0.0) {
    deviated_since_s_ = state.time_s;
  }
  const double tau = profile_.reaction_delay_s;
  if (state.time_s < tap_until_s_) {
    u = tap_u_;
    return true;
  }
  if (state.time_s >= watch_until_s_ && deviated_since_s_ >= 0.0 &&
      state.time_s - deviated_since_s_ >= profile_.patience_s) {
    tap_u_ = profile_.gain_per_m * deviation;
    tap_until_s_ = state.time_s + kTapS;
    watch_until_s_ = state.time_s + kTapS + 2.0 * tau;
    u = tap_u_;
    return true;
  }
  return false;
}

void ScriptedTeacher::add_stall_push(const control::RobotState& state, const PathPoint& closest,
                                     bool finished, Eigen::Vector3d& u) {
  // Stalled before the end: push on, along the force the task needs where it needs one along
  // the motion (the plug that does not come out is pulled); where the force is across the motion
  // (the sponge pressed on the board) the robot is pushed on along the path.
  const Eigen::Vector3d& p = state.p_WE_m;
  const double speed = state.V_WE.head<3>().norm();
  if (speed < kStallSpeedMps && !finished) {
    if (stall_since_s_ < 0.0) stall_since_s_ = state.time_s;
  } else if (speed > 2.0 * kStallSpeedMps || finished) {
    stall_since_s_ = -1.0;
  }
  if (stall_since_s_ < 0.0 || state.time_s - stall_since_s_ < profile_.patience_s) return;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  const ForceRegion* stall_region = intent_.force_region_at(p);
  if (stall_region != nullptr && !across_motion(*stall_region, closest)) {
    direction = stall_region->direction_W;
  } else {
    const Eigen::Vector3d ahead = intent_.position_at(closest.time_s + 0.5) - p;
    if (ahead.norm() > 1e-6) direction = ahead.normalized();
  }
  const double pushing_s = state.time_s - stall_since_s_ - profile_.patience_s;
  u += profile_.push_input * std::min(1.0, pushing_s / kPushBuildUpS) * direction;
}

void ScriptedTeacher::add_press_push(const control::RobotState& state, const TaskProgress& progress,
                                     const PathPoint& closest, bool finished, Eigen::Vector3d& u) {
  // Pressing too lightly where the task needs force across the motion (the sponge on the
  // board): push along the force after patience. Force along the motion (pulling, pushing a
  // box, inserting) is left to the stall rule: a person does not push on into a vanished box.
  const ForceRegion* region = intent_.force_region_at(state.p_WE_m);
  const bool across = region != nullptr && across_motion(*region, closest);
  // The contact's force on the TCP, negated: what the robot applies along the region's direction.
  const double applied_n =
      region != nullptr ? -progress.contact_force_W_n.dot(region->direction_W) : 0.0;
  if (across && !finished && applied_n < kLightPressFraction * region->force_n) {
    if (light_since_s_ < 0.0) light_since_s_ = state.time_s;
  } else if (!across || finished || applied_n >= kFirmPressFraction * region->force_n) {
    light_since_s_ = -1.0;
  }
  if (light_since_s_ < 0.0 || state.time_s - light_since_s_ < profile_.patience_s) return;
  const double pressing_s = state.time_s - light_since_s_ - profile_.patience_s;
  u += profile_.push_input * std::min(1.0, pressing_s / kPushBuildUpS) * region->direction_W;
}

void ScriptedTeacher::add_motor_noise(Eigen::Vector3d& u) {
  // A constant part and one that grows with the command (teacher_profile.hpp), then the knob's
  // travel and the person's dead band.
  const double noise_sd =
      std::hypot(profile_.input_noise, profile_.signal_dependent_noise * u.norm());
  for (int axis = 0; axis < 3; ++axis) u[axis] += noise_sd * random_.standard_normal();
  u = u.cwiseMax(-1.0).cwiseMin(1.0);
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(u[axis]) < profile_.dead_band) u[axis] = 0.0;
  }
}

TeleopInput ScriptedTeacher::perceive(const control::RobotState& state,
                                      const TaskProgress& progress) {
  TeleopInput in;
  // Where on the intended path the robot is.
  const PathPoint closest = closest_on_path(state.p_WE_m);
  path_time_s_ = closest.time_s;
  const bool at_end = at_path_end(state.p_WE_m);
  const bool finished = progress.success || at_end;

  deviation_tap(state, in.u);
  add_stall_push(state, closest, finished, in.u);
  add_press_push(state, progress, closest, finished, in.u);
  if (!in.u.isZero()) add_motor_noise(in.u);

  // The goal button: once per arrival, when the robot comes to rest at the end of the path.
  // A robot settling there crosses the "at rest" speed a few times; a person who has labelled
  // the goal does not label it again until the robot has left the goal and come back. Not on a
  // periodic task: its skill is the cycle, and a goal label (zero attractor distance at maximum
  // stiffness) on the loop is a rest point the next loop stops at.
  const double speed = state.V_WE.head<3>().norm();
  const bool at_rest_at_end = intent_.loops == 1 && at_end && speed < 2.0 * kStallSpeedMps;
  in.goal_pressed = at_rest_at_end && !goal_labelled_on_this_arrival_;
  if (in.goal_pressed) goal_labelled_on_this_arrival_ = true;
  if (!at_end) goal_labelled_on_this_arrival_ = false;
  return in;
}

TeleopInput ScriptedTeacher::feedback(const control::RobotState& state,
                                      const TaskProgress& progress) {
  pending_.push_back({state.time_s + profile_.reaction_delay_s, perceive(state, progress)});
  bool goal_pressed = false;
  // What the person decided reaction_delay_s ago reaches the device now.
  while (!pending_.empty() && pending_.front().act_time_s <= state.time_s + 1e-9) {
    current_ = pending_.front().input;
    goal_pressed = goal_pressed || current_.goal_pressed;
    pending_.pop_front();
  }
  TeleopInput out = current_;
  out.goal_pressed = goal_pressed;
  return out;
}

}  // namespace ilosa::tasks
