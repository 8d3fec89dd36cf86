#include "control/motion_peaks.hpp"

#include <algorithm>
#include <cmath>

namespace ilosa::control {

void MotionPeaks::merge(const MotionPeaks& other) {
  if (other.joint_acceleration_ratio > joint_acceleration_ratio) {
    joint_acceleration_ratio = other.joint_acceleration_ratio;
    joint = other.joint;
    joint_acceleration_rad_per_s2 = other.joint_acceleration_rad_per_s2;
  }
  tcp_acceleration_m_per_s2 = std::max(tcp_acceleration_m_per_s2, other.tcp_acceleration_m_per_s2);
  tcp_angular_acceleration_rad_per_s2 =
      std::max(tcp_angular_acceleration_rad_per_s2, other.tcp_angular_acceleration_rad_per_s2);
  ticks += other.ticks;
}

void MotionPeakTracker::restart_from(const RobotState& state) {
  qd_previous_ = state.qd_rad_per_s;
  V_previous_ = state.V_WE;
  has_previous_ = true;
}

void MotionPeakTracker::add(const PandaParameters& params, const RobotState& s, double h_s) {
  if (has_previous_) {
    const Vector7d qdd = (s.qd_rad_per_s - qd_previous_) / h_s;
    for (int i = 0; i < kNumJoints; ++i) {
      const double ratio = std::abs(qdd[i]) / params.qdd_max_rad_per_s2[i];
      if (ratio > peaks_.joint_acceleration_ratio) {
        peaks_.joint_acceleration_ratio = ratio;
        peaks_.joint = i + 1;
        peaks_.joint_acceleration_rad_per_s2 = qdd[i];
      }
    }
    const Vector6d Vdot = (s.V_WE - V_previous_) / h_s;
    peaks_.tcp_acceleration_m_per_s2 =
        std::max(peaks_.tcp_acceleration_m_per_s2, Vdot.head<3>().norm());
    peaks_.tcp_angular_acceleration_rad_per_s2 =
        std::max(peaks_.tcp_angular_acceleration_rad_per_s2, Vdot.tail<3>().norm());
    ++peaks_.ticks;
  }
  restart_from(s);
}

}  // namespace ilosa::control
