#include "tasks/demonstration_hand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "tasks/seeded_random.hpp"

namespace ilosa::tasks {
namespace {

/// Below this TCP speed along a force region's direction the robot does not give (m/s).
constexpr double kStallSpeedMps = 0.01;
/// How long the demonstration goes on after the path's end, so the hand settles at the goal (s).
/// Not on a periodic task: its path ends on the loop, and samples at rest there (attractor
/// targets 0) are a rest point the learned loop stops at; the person stops the recording while
/// still wiping.
constexpr double kDemonstrationHoldS = 1.0;
/// The hand's target waits while the TCP lags it by more than this (m).
constexpr double kMaxHandLeadM = 0.05;
/// Where force is needed, the hand pushes this much beyond the force the intent states.
constexpr double kForceMargin = 1.25;
/// How fast the person's extra push builds up while the robot does not give (N/s).
constexpr double kPushRampNPerS = 40.0;
/// The demonstration's wobble fades out over this distance from a force region (m).
constexpr double kPrecisionRampM = 0.03;

/// The person's wrist holding the tool's orientation while dragging the arm: a rotational
/// spring-damper about the intended orientation.
control::Vector6d wrist_wrench(const Eigen::Quaterniond& Q_target, const control::RobotState& s) {
  constexpr double kStiffnessNmPerRad = 5.0;
  constexpr double kDampingNmsPerRad = 0.5;
  Eigen::Quaterniond error = Q_target * s.Q_WE.inverse();
  if (error.w() < 0.0) error.coeffs() = -error.coeffs();  // the short way round
  const Eigen::AngleAxisd axis_angle(error);
  control::Vector6d F = control::Vector6d::Zero();
  F.tail<3>() = kStiffnessNmPerRad * axis_angle.angle() * axis_angle.axis() -
                kDampingNmsPerRad * s.V_WE.tail<3>();
  return F;
}

/// A smooth deviation of the person's hand from the intended path: two sinusoids per axis with
/// random frequency (0.15–0.6 Hz) and phase, zero at the start and the end of the motion.
class Wobble {
 public:
  Wobble(SeededRandom& random, double amplitude_m, double duration_s)
      : amplitude_m_(amplitude_m), duration_s_(duration_s) {
    for (int k = 0; k < 2; ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        frequency_hz_[k][axis] = random.uniform(0.15, 0.6);
        phase_rad_[k][axis] = random.uniform(0.0, 2.0 * kPi);
      }
    }
  }
  Eigen::Vector3d at(double t_s) const {
    if (duration_s_ <= 0.0 || amplitude_m_ == 0.0) return Eigen::Vector3d::Zero();
    const double tau = std::clamp(t_s, 0.0, duration_s_);
    const double envelope = std::sin(kPi * tau / duration_s_);
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    for (int k = 0; k < 2; ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        offset[axis] +=
            0.5 * std::sin(2.0 * kPi * frequency_hz_[k][axis] * tau + phase_rad_[k][axis]);
      }
    }
    return amplitude_m_ * envelope * offset;
  }

 private:
  double amplitude_m_;
  double duration_s_;
  double frequency_hz_[2][3] = {};
  double phase_rad_[2][3] = {};
};

/// A person is careful where the task needs force (the plug in front of its socket, the sponge
/// on the board): the wobble fades out within kPrecisionRampM of every force region.
double precision_factor(const TaskIntent& intent, const Eigen::Vector3d& p_W) {
  double factor = 1.0;
  for (const ForceRegion& region : intent.force_regions) {
    const double outside_m = (p_W - region.center_W_m).norm() - region.radius_m;
    factor = std::min(factor, std::clamp(outside_m / kPrecisionRampM, 0.0, 1.0));
  }
  return factor;
}

}  // namespace

struct DemonstrationHand::Impl {
  Impl(const Task& task, const TeacherProfile& profile, std::uint64_t seed, int index)
      : intent(task.intent(index)),
        scale(profile.demo_time_scale),
        motion_s(intent.duration_s() * scale),
        random(SeededRandom::derived(seed, 1, static_cast<std::uint64_t>(index))),
        wobble(random, profile.path_wobble_m, motion_s),
        hand_stiffness_n_per_m(profile.hand_stiffness_n_per_m),
        hand([this](double /*time_s*/) { return Eigen::Vector3d(nominal(tau_s) + push_offset_m); },
             hand_options(profile)) {}

  static control::TeacherHand::Options hand_options(const TeacherProfile& profile) {
    control::TeacherHand::Options options;
    options.stiffness_n_per_m = profile.hand_stiffness_n_per_m;
    options.damping_ns_per_m = profile.hand_damping_ns_per_m;
    options.max_force_n = profile.max_hand_force_n;
    return options;
  }
  Eigen::Vector3d nominal(double tau) const {
    const Eigen::Vector3d on_path = intent.position_at(tau / scale);
    return Eigen::Vector3d(on_path + precision_factor(intent, on_path) * wobble.at(tau));
  }

  TaskIntent intent;
  double scale;
  double motion_s;
  SeededRandom random;
  Wobble wobble;
  double hand_stiffness_n_per_m;
  double t0_s = 0.0;
  double give_up_s = 0.0;
  double tau_s = 0.0;
  double push_force_n = 0.0;
  Eigen::Vector3d push_offset_m = Eigen::Vector3d::Zero();
  double motion_end_s = std::numeric_limits<double>::quiet_NaN();
  control::TeacherHand hand;
};

DemonstrationHand::DemonstrationHand(const Task& task, const TeacherProfile& profile,
                                     std::uint64_t seed, int index,
                                     const control::RobotState& start) {
  require(index >= 0, "teacher: demonstration index must be >= 0, got ", index);
  impl_ = std::make_unique<Impl>(task, profile, seed, index);
  impl_->intent.validate(task.name());
  const double start_offset_m = (start.p_WE_m - impl_->intent.path.front().p_WE_m).norm();
  require(start_offset_m < 0.02, "teacher: the robot is ", start_offset_m,
          " m from the start of task '", task.name(),
          "'s path; call task.reset(robot) before demonstrate()");
  impl_->t0_s = start.time_s;
  // A person gives up on a motion that does not follow (the recording then shows it).
  impl_->give_up_s = std::max(3.0 * impl_->motion_s, impl_->motion_s + 10.0);
}

DemonstrationHand::~DemonstrationHand() = default;

const TaskIntent& DemonstrationHand::intent() const { return impl_->intent; }

double DemonstrationHand::hold_s() { return kDemonstrationHoldS; }

void DemonstrationHand::update(const control::RobotState& state, double policy_period_s) {
  Impl& p = *impl_;
  if ((state.p_WE_m - p.nominal(p.tau_s)).norm() < kMaxHandLeadM) {
    p.tau_s = std::min(p.tau_s + policy_period_s, p.motion_s);
  }
  // Where the task needs force, the person pushes harder while the robot does not give (slow
  // along the force's direction), up to kForceMargin × the force; a robot moving freely is not
  // shoved (a plug is not rammed onto its socket).
  const ForceRegion* region = p.intent.force_region_at(state.p_WE_m);
  if (region == nullptr) {
    p.push_force_n = 0.0;
  } else if (state.V_WE.head<3>().dot(region->direction_W) < kStallSpeedMps) {
    p.push_force_n =
        std::min(p.push_force_n + kPushRampNPerS * policy_period_s, kForceMargin * region->force_n);
  }
  p.push_offset_m =
      region != nullptr
          ? Eigen::Vector3d(region->direction_W * p.push_force_n / p.hand_stiffness_n_per_m)
          : Eigen::Vector3d::Zero();
}

bool DemonstrationHand::moving(double time_s) const {
  return impl_->tau_s < impl_->motion_s && time_s - impl_->t0_s < impl_->give_up_s;
}

bool DemonstrationHand::finished(double time_s) {
  if (moving(time_s)) return false;
  if (std::isnan(impl_->motion_end_s)) impl_->motion_end_s = time_s;
  const double hold = impl_->intent.loops == 1 ? kDemonstrationHoldS : 0.0;
  return time_s - impl_->motion_end_s >= hold - 1e-9;
}

control::Vector6d DemonstrationHand::wrench(const control::RobotState& state) {
  return impl_->hand.wrench(state) + wrist_wrench(impl_->intent.Q_WE, state);
}

}  // namespace ilosa::tasks
