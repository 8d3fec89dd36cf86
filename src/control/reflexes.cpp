#include "control/reflexes.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::control {
namespace {

// Round-off of limits the controller itself keeps exactly (its 1 Nm per tick rate limit is the
// robot's 1000 Nm/s; its torque saturation is the robot's τ_max).
constexpr double kRelativeSlack = 1e-9;

bool over(double value, double limit) {
  return std::abs(value) > limit * (1.0 + kRelativeSlack) + kRelativeSlack;
}

Reflex joint_reflex(const char* limit, int index, double at_s, double limit_value, double value) {
  return Reflex{limit, index + 1, at_s, limit_value, value};
}

}  // namespace

ReflexMode parse_reflex_mode(const std::string& text, const std::string& field) {
  if (text == "franka") return ReflexMode::kFranka;
  if (text == "off") return ReflexMode::kOff;
  throw InvalidInput(field + ": must be 'franka' or 'off', got '" + text + "'");
}

const char* reflex_mode_name(ReflexMode mode) {
  return mode == ReflexMode::kFranka ? "franka" : "off";
}

void CollisionThresholds::validate() const {
  require(joint_torque_nm.allFinite() && (joint_torque_nm.array() > 0.0).all(),
          "collision thresholds: joint_torque_nm must be > 0 and finite, got [",
          joint_torque_nm.transpose(), "]");
  require(cartesian_wrench.allFinite() && (cartesian_wrench.array() > 0.0).all(),
          "collision thresholds: cartesian_wrench must be > 0 and finite, got [",
          cartesian_wrench.transpose(), "]");
}

std::optional<Reflex> check_reflex_limits(const PandaParameters& p,
                                          const CartesianLimits& cartesian,
                                          const CollisionThresholds& collision, const RobotState& s,
                                          const Vector7d& tau_d_previous_nm, double period_s) {
  const double t = s.time_s;
  for (int i = 0; i < kNumJoints; ++i) {
    const double q = s.q_rad[i];
    if (q < p.q_min_rad[i] || q > p.q_max_rad[i]) {
      return joint_reflex("joint_position", i, t,
                          q < p.q_min_rad[i] ? p.q_min_rad[i] : p.q_max_rad[i], q);
    }
  }
  for (int i = 0; i < kNumJoints; ++i) {
    if (over(s.qd_rad_per_s[i], p.qd_max_rad_per_s[i]))
      return joint_reflex("joint_velocity", i, t, p.qd_max_rad_per_s[i], s.qd_rad_per_s[i]);
  }
  for (int i = 0; i < kNumJoints; ++i) {
    if (over(s.tau_J_nm[i], p.tau_max_nm[i]))
      return joint_reflex("joint_torque", i, t, p.tau_max_nm[i], s.tau_J_nm[i]);
  }
  for (int i = 0; i < kNumJoints; ++i) {
    const double rate = (s.tau_J_d_nm[i] - tau_d_previous_nm[i]) / period_s;
    if (over(rate, p.tau_rate_max_nm_per_s[i]))
      return joint_reflex("joint_torque_rate", i, t, p.tau_rate_max_nm_per_s[i], rate);
  }
  const double v = s.V_WE.head<3>().norm();
  if (over(v, cartesian.translation_m_per_s))
    return Reflex{"cartesian_translation_velocity", 0, t, cartesian.translation_m_per_s, v};
  const double w = s.V_WE.tail<3>().norm();
  if (over(w, cartesian.rotation_rad_per_s))
    return Reflex{"cartesian_rotation_velocity", 0, t, cartesian.rotation_rad_per_s, w};
  for (int i = 0; i < kNumJoints; ++i) {
    if (over(s.tau_ext_nm[i], collision.joint_torque_nm[i]))
      return joint_reflex("joint_reflex", i, t, collision.joint_torque_nm[i], s.tau_ext_nm[i]);
  }
  for (int i = 0; i < 6; ++i) {
    if (over(s.F_ext_hat_WE[i], collision.cartesian_wrench[i]))
      return Reflex{"cartesian_reflex", i + 1, t, collision.cartesian_wrench[i], s.F_ext_hat_WE[i]};
  }
  return std::nullopt;
}

}  // namespace ilosa::control
