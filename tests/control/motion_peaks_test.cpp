// The arm's peak accelerations against the Panda's acceleration limits (measured, not reflexes
// under torque control): the tracker's finite differences at the control rate, and the
// simulated arm measuring every tick it moves but not its stop on the brakes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "control/motion_peaks.hpp"
#include "control/simbody_panda.hpp"
#include "hand_shove.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::control {
namespace {

TEST(MotionPeaks, TheTrackerDividesEachTicksVelocityChangeByTheTick) {
  const PandaParameters& p = panda_parameters();
  MotionPeakTracker tracker;
  RobotState s;
  tracker.add(p, s, 0.001);
  EXPECT_EQ(tracker.peaks().ticks, 0);  // one state: no difference yet
  s.qd_rad_per_s[1] = -0.015;           // joint 2: -15 rad/s² against its 7.5
  s.qd_rad_per_s[6] = 0.03;             // joint 7: 30 rad/s² against its 20
  s.V_WE[1] = 0.026;                    // 26 m/s² at the TCP
  s.V_WE[3] = 0.05;                     // 50 rad/s²
  tracker.add(p, s, 0.001);
  EXPECT_EQ(tracker.peaks().ticks, 1);
  EXPECT_NEAR(tracker.peaks().joint_acceleration_ratio, 2.0, 1e-9);
  EXPECT_EQ(tracker.peaks().joint, 2);
  EXPECT_NEAR(tracker.peaks().joint_acceleration_rad_per_s2, -15.0, 1e-9);
  EXPECT_NEAR(tracker.peaks().tcp_acceleration_m_per_s2, 26.0, 1e-9);
  EXPECT_NEAR(tracker.peaks().tcp_angular_acceleration_rad_per_s2, 50.0, 1e-9);
  // A jump of the state (a reset) is no acceleration.
  s.qd_rad_per_s.setConstant(2.0);
  tracker.restart_from(s);
  tracker.add(p, s, 0.001);
  EXPECT_NEAR(tracker.peaks().joint_acceleration_ratio, 2.0, 1e-9);
  EXPECT_EQ(tracker.peaks().ticks, 2);
  // Peaks over several roll-outs keep the larger.
  MotionPeaks a = tracker.peaks();
  MotionPeaks b;
  b.joint_acceleration_ratio = 3.0;
  b.joint = 5;
  b.tcp_acceleration_m_per_s2 = 1.0;
  a.merge(b);
  EXPECT_EQ(a.joint, 5);
  EXPECT_EQ(a.joint_acceleration_ratio, 3.0);
  EXPECT_NEAR(a.tcp_acceleration_m_per_s2, 26.0, 1e-9);
  tracker.reset();
  EXPECT_EQ(tracker.peaks().ticks, 0);
  tracker.add(p, s, 0.001);  // from the last state on
  EXPECT_EQ(tracker.peaks().ticks, 1);
  EXPECT_EQ(tracker.peaks().joint_acceleration_ratio, 0.0);
}

struct Shove {
  MotionPeaks tracked;
  double moving_ratio = 0.0;      // max |Δq̇_i| / h / q̈_max,i over ticks before any brake
  double with_brake_ratio = 0.0;  // the same including the ticks on the brakes
  double moving_tcp_mps2 = 0.0;
  bool reflex = false;
};

// 200 N on the hand for 0.3 s, beyond what the Panda allows (reflexes_test.cpp).
Shove shove(ReflexMode mode) {
  SimbodyPandaOptions options;
  options.reflexes = mode;
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  add_hand_shove(robot);
  const PandaParameters& p = panda_parameters();
  const double h = robot.control_period_s();
  Shove out;
  Vector7d qd = robot.state().qd_rad_per_s;
  Vector6d V = robot.state().V_WE;
  bool braked = false;
  for (int k = 0; k < 400; ++k) {
    robot.run_ticks(1);
    const RobotState& s = robot.state();
    const double ratio =
        ((s.qd_rad_per_s - qd) / h).cwiseAbs().cwiseQuotient(p.qdd_max_rad_per_s2).maxCoeff();
    out.with_brake_ratio = std::max(out.with_brake_ratio, ratio);
    if (!braked) {
      out.moving_ratio = std::max(out.moving_ratio, ratio);
      out.moving_tcp_mps2 = std::max(out.moving_tcp_mps2, ((s.V_WE - V) / h).head<3>().norm());
    }
    braked = robot.reflex().has_value();
    qd = s.qd_rad_per_s;
    V = s.V_WE;
  }
  out.tracked = robot.motion_peaks();
  out.reflex = robot.reflex().has_value();
  return out;
}

TEST(MotionPeaks, TheSimulatedArmIsMeasuredEveryTickItMovesAndNotOnItsBrakes) {
  const Shove off = shove(ReflexMode::kOff);
  const Shove franka = shove(ReflexMode::kFranka);
  std::printf(
      "shove: peak joint acceleration %.1f x its limit (joint %d), TCP %.1f m/s^2 without "
      "reflexes; %.1f x, %.1f m/s^2 up to the reflex (the brakes' stop: %.0f x)\n",
      off.tracked.joint_acceleration_ratio, off.tracked.joint,
      off.tracked.tcp_acceleration_m_per_s2, franka.tracked.joint_acceleration_ratio,
      franka.tracked.tcp_acceleration_m_per_s2, franka.with_brake_ratio);
  EXPECT_FALSE(off.reflex);
  EXPECT_EQ(off.tracked.ticks, 400);
  EXPECT_NEAR(off.tracked.joint_acceleration_ratio, off.moving_ratio, 1e-9);
  EXPECT_NEAR(off.tracked.tcp_acceleration_m_per_s2, off.moving_tcp_mps2, 1e-9);
  // The shove accelerates the arm past the data sheet's numbers: nothing stops it there.
  EXPECT_GT(off.tracked.joint_acceleration_ratio, 1.0);
  EXPECT_GT(off.tracked.tcp_acceleration_m_per_s2, 13.0);
  ASSERT_TRUE(franka.reflex);
  EXPECT_LT(franka.tracked.ticks, 400);
  EXPECT_NEAR(franka.tracked.joint_acceleration_ratio, franka.moving_ratio, 1e-9);
  // The brakes stop the arm within a tick: a deceleration the peaks leave out.
  EXPECT_GT(franka.with_brake_ratio, 2.0 * franka.tracked.joint_acceleration_ratio);
  // A reset of the peaks starts over; a jump of the state is not counted.
  SimbodyPanda robot;
  robot.run_ticks(5);
  robot.set_joint_state(panda_parameters().q_start_rad, Vector7d::Constant(0.5));
  robot.reset_motion_peaks();
  robot.set_joint_state(panda_parameters().q_start_rad, Vector7d::Zero());
  robot.run_ticks(3);
  EXPECT_EQ(robot.motion_peaks().ticks, 3);
  EXPECT_LT(robot.motion_peaks().joint_acceleration_ratio, 0.1);
}

}  // namespace
}  // namespace ilosa::control
