#include "control/external_forces.hpp"

#include <cmath>
#include <utility>

#include "common/errors.hpp"
#include "common/math_constants.hpp"

namespace ilosa::control {

ScheduledWrench::ScheduledWrench(std::vector<Segment> segments) : segments_(std::move(segments)) {
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    require(std::isfinite(s.start_s) && std::isfinite(s.end_s) && s.end_s > s.start_s,
            "scheduled wrench: segment ", i, " needs start_s < end_s, got [", s.start_s, ", ",
            s.end_s, ")");
    require(s.F_W.allFinite(), "scheduled wrench: segment ", i, " has a non-finite wrench");
  }
}

Vector6d ScheduledWrench::wrench(const RobotState& state) {
  Vector6d F = Vector6d::Zero();
  for (const Segment& s : segments_) {
    if (state.time_s >= s.start_s && state.time_s < s.end_s) F += s.F_W;
  }
  return F;
}

void RandomForceDisturbance::Options::validate() const {
  require(std::isfinite(mean_n), "random disturbance: mean_n must be finite, got ", mean_n);
  require(stddev_n >= 0.0 && std::isfinite(stddev_n),
          "random disturbance: stddev_n must be >= 0, got ", stddev_n);
  require(period_s > 0.0, "random disturbance: period_s must be > 0, got ", period_s);
  require(hold_s > 0.0 && hold_s <= period_s,
          "random disturbance: hold_s must be in (0, period_s], got ", hold_s);
  require(axes.allFinite(), "random disturbance: axes must be finite");
  require(end_s > start_s, "random disturbance: end_s must be > start_s, got ", end_s);
}

RandomForceDisturbance::RandomForceDisturbance(const Options& options)
    : options_(options), rng_state_(options.seed) {
  options_.validate();
}

double RandomForceDisturbance::uniform01() {
  const std::uint64_t z = splitmix64_next(rng_state_);
  return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double RandomForceDisturbance::standard_normal() {
  const double u1 = uniform01();
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
}

Vector6d RandomForceDisturbance::wrench(const RobotState& state) {
  Vector6d F = Vector6d::Zero();
  const double t = state.time_s - options_.start_s;
  if (t < 0.0 || state.time_s >= options_.end_s) return F;
  const long index = static_cast<long>(std::floor(t / options_.period_s));
  while (period_index_ < index) {  // draw once per period, also for skipped ones
    ++period_index_;
    for (int a = 0; a < 3; ++a) {
      double f = options_.mean_n + options_.stddev_n * standard_normal();
      if (options_.random_sign && uniform01() < 0.5) f = -f;
      force_W_[a] = f * options_.axes[a];
    }
  }
  if (t - static_cast<double>(index) * options_.period_s < options_.hold_s) F.head<3>() = force_W_;
  return F;
}

void TeacherHand::Options::validate() const {
  require(stiffness_n_per_m >= 0.0, "teacher hand: stiffness_n_per_m must be >= 0, got ",
          stiffness_n_per_m);
  require(damping_ns_per_m >= 0.0, "teacher hand: damping_ns_per_m must be >= 0, got ",
          damping_ns_per_m);
  require(max_force_n > 0.0, "teacher hand: max_force_n must be > 0, got ", max_force_n);
}

TeacherHand::TeacherHand(Target target_W, const Options& options)
    : target_W_(std::move(target_W)), options_(options) {
  options_.validate();
  require(static_cast<bool>(target_W_), "teacher hand: the target function is empty");
}

Vector6d TeacherHand::wrench(const RobotState& state) {
  const Eigen::Vector3d target = target_W_(state.time_s);
  require(target.allFinite(), "teacher hand: target at t = ", state.time_s, " is not finite");
  Eigen::Vector3d f = options_.stiffness_n_per_m * (target - state.p_WE_m) -
                      options_.damping_ns_per_m * state.V_WE.head<3>();
  const double norm = f.norm();
  if (norm > options_.max_force_n) f *= options_.max_force_n / norm;
  Vector6d F = Vector6d::Zero();
  F.head<3>() = f;
  return F;
}

}  // namespace ilosa::control
