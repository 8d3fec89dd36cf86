#pragma once
// How hard the simulated arm accelerates, against the acceleration limits of the Panda's data
// sheet (docs/reference/panda.md: q̈_max per joint, 13 m/s² and 25 rad/s² at the TCP).
//
// Those limits are not reflexes under torque control. libfranka checks them as *necessary
// conditions of commanded trajectories* (Franka's "Control parameters specifications": q̈_c and
// p̈_c of joint and Cartesian motion generators; a controller's only necessary condition is the
// torque rate), and `Robot::control(std::function<Torques(...)>)` runs its torque callback
// with a motion generator that commands zero joint velocity (older versions: no motion
// generator at all), so no acceleration error can fire; franka::Errors has no error for a
// measured acceleration, only the `*_motion_generator_acceleration_discontinuity` of commanded
// signals. A torque-controlled arm accelerates as far as its torques allow. So the simulation
// does not stop on them, but measures them, so that a reader sees how far past those numbers a
// roll-out goes: the peaks here, per roll-out, in metrics.json and the report.
//
// The accelerations are velocity differences over one 1 kHz control tick, (q̇_k − q̇_{k−1}) / h
// and (V_k − V_{k−1}) / h with V = J q̇ the TCP's twist, as a 1 kHz robot state would give them.
// A jump of the state (set_joint_state) and the ticks on the brakes (after a reflex) are not a
// motion of the arm and are not counted.
#include "control/panda_parameters.hpp"
#include "control/robot.hpp"

namespace ilosa::control {

struct MotionPeaks {
  /// max over ticks and joints of |q̈_i| / q̈_max,i, the joint (1..7) and its q̈ (rad/s², signed).
  double joint_acceleration_ratio = 0.0;
  int joint = 0;
  double joint_acceleration_rad_per_s2 = 0.0;
  /// max over ticks of |v̇| (m/s²) and |ω̇| (rad/s²) of the TCP.
  double tcp_acceleration_m_per_s2 = 0.0;
  double tcp_angular_acceleration_rad_per_s2 = 0.0;
  long ticks = 0;  ///< ticks measured

  /// The larger of each peak of the two (for peaks over several roll-outs).
  void merge(const MotionPeaks& other);
};

class MotionPeakTracker {
 public:
  /// The next difference starts from `state` (after a jump of the state: no acceleration).
  void restart_from(const RobotState& state);
  /// Peaks back to zero (the previous state is kept).
  void reset() { peaks_ = MotionPeaks{}; }
  /// One control tick's state; `h_s` the tick's period.
  void add(const PandaParameters& params, const RobotState& state, double h_s);
  const MotionPeaks& peaks() const { return peaks_; }

 private:
  MotionPeaks peaks_;
  bool has_previous_ = false;
  Vector7d qd_previous_ = Vector7d::Zero();
  Vector6d V_previous_ = Vector6d::Zero();
};

}  // namespace ilosa::control
