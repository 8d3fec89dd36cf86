// The Panda's reflexes in the simulated arm: every watched limit is reported by name, a broken
// limit stops the arm on its brakes, set_joint_state recovers, and `off` lets the arm go on.
#include <gtest/gtest.h>

#include <memory>

#include "common/errors.hpp"
#include "control/external_forces.hpp"
#include "control/reflexes.hpp"
#include "control/simbody_panda.hpp"

namespace ilosa::control {
namespace {

RobotState at_rest() {
  RobotState s;
  s.time_s = 1.5;
  s.q_rad = panda_parameters().q_start_rad;
  return s;
}

TEST(Reflexes, EachLimitIsReportedWithItsValue) {
  const PandaParameters& p = panda_parameters();
  const CartesianLimits cartesian;
  const Vector7d zero = Vector7d::Zero();
  EXPECT_FALSE(check_reflex_limits(p, cartesian, at_rest(), zero, 0.001));

  RobotState s = at_rest();
  s.q_rad[3] = -0.05;  // joint 4's upper limit is -0.0698
  auto r = check_reflex_limits(p, cartesian, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_position");
  EXPECT_EQ(r->joint, 4);
  EXPECT_DOUBLE_EQ(r->limit_value, -0.0698);
  EXPECT_DOUBLE_EQ(r->value, -0.05);
  EXPECT_DOUBLE_EQ(r->at_s, 1.5);

  s = at_rest();
  s.qd_rad_per_s[5] = -2.9;  // the insertion's wrist: limit 2.61
  r = check_reflex_limits(p, cartesian, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_velocity");
  EXPECT_EQ(r->joint, 6);
  EXPECT_DOUBLE_EQ(r->value, -2.9);
  s.qd_rad_per_s[5] = 2.6;  // within
  EXPECT_FALSE(check_reflex_limits(p, cartesian, s, zero, 0.001));

  s = at_rest();
  s.tau_J_nm[4] = 12.5;
  r = check_reflex_limits(p, cartesian, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_torque");
  EXPECT_EQ(r->joint, 5);

  s = at_rest();
  s.tau_J_d_nm[0] = 1.0;  // exactly the controller's 1 Nm per tick: allowed
  EXPECT_FALSE(check_reflex_limits(p, cartesian, s, zero, 0.001));
  s.tau_J_d_nm[0] = 1.5;
  r = check_reflex_limits(p, cartesian, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_torque_rate");
  EXPECT_NEAR(r->value, 1500.0, 1e-9);
  EXPECT_DOUBLE_EQ(r->limit_value, 1000.0);

  s = at_rest();
  s.V_WE.head<3>() << 1.0, 1.0, 1.0;  // 1.73 m/s
  r = check_reflex_limits(p, cartesian, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "cartesian_translation_velocity");
  EXPECT_EQ(r->joint, 0);
  EXPECT_NEAR(r->value, 1.7320508, 1e-6);

  s = at_rest();
  s.V_WE.tail<3>() << 0.0, 2.6, 0.0;
  r = check_reflex_limits(p, cartesian, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "cartesian_rotation_velocity");
}

TEST(Reflexes, ModeNamesAreParsedAndBadOnesNamed) {
  EXPECT_EQ(parse_reflex_mode("franka", "robot.reflexes"), ReflexMode::kFranka);
  EXPECT_EQ(parse_reflex_mode("off", "robot.reflexes"), ReflexMode::kOff);
  try {
    parse_reflex_mode("on", "robot.reflexes");
    FAIL() << "no error for 'on'";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("robot.reflexes"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'on'"), std::string::npos);
  }
}

// A hard shove of the hand (200 N for 0.3 s, as a falling weight would give) drives the TCP past
// 1.7 m/s within a few tenths of a second.
struct ShoveResult {
  double peak_tcp_speed_m_per_s = 0.0;
  double peak_joint_speed_ratio = 0.0;  // max |qd_i| / qd_max_i
  std::optional<Reflex> reflex;
  Vector7d q_at_end = Vector7d::Zero();
  Vector7d q_after_reflex = Vector7d::Zero();
  double max_qd_after_reflex = 0.0;
};

ShoveResult shove(ReflexMode mode) {
  SimbodyPandaOptions options;
  options.reflexes = mode;
  SimbodyPanda robot(options);
  Vector6d F = Vector6d::Zero();
  F[1] = 200.0;
  robot.add_tcp_wrench_source(
      std::make_shared<ScheduledWrench>(std::vector<ScheduledWrench::Segment>{{0.0, 0.3, F}}));
  ShoveResult out;
  const PandaParameters& p = panda_parameters();
  for (int k = 0; k < 600; ++k) {
    robot.run_ticks(1);
    const RobotState& s = robot.state();
    out.peak_tcp_speed_m_per_s = std::max(out.peak_tcp_speed_m_per_s, s.V_WE.head<3>().norm());
    out.peak_joint_speed_ratio =
        std::max(out.peak_joint_speed_ratio,
                 (s.qd_rad_per_s.cwiseAbs().cwiseQuotient(p.qd_max_rad_per_s)).maxCoeff());
    if (robot.reflex() && !out.reflex) {
      out.reflex = robot.reflex();
      out.q_after_reflex = s.q_rad;
    } else if (out.reflex) {
      out.max_qd_after_reflex =
          std::max(out.max_qd_after_reflex, s.qd_rad_per_s.cwiseAbs().maxCoeff());
    }
  }
  out.q_at_end = robot.state().q_rad;
  return out;
}

TEST(Reflexes, AShoveThatBreaksALimitStopsTheArmOnItsBrakes) {
  const ShoveResult off = shove(ReflexMode::kOff);
  const ShoveResult franka = shove(ReflexMode::kFranka);
  std::printf(
      "shove: without reflexes the TCP reaches %.2f m/s (joints at %.2f x their limit); "
      "with them: %s at %.3f s (value %.3f, limit %.3f), peak %.2f m/s\n",
      off.peak_tcp_speed_m_per_s, off.peak_joint_speed_ratio,
      franka.reflex ? franka.reflex->limit.c_str() : "none",
      franka.reflex ? franka.reflex->at_s : -1.0, franka.reflex ? franka.reflex->value : 0.0,
      franka.reflex ? franka.reflex->limit_value : 0.0, franka.peak_tcp_speed_m_per_s);
  // The shove is beyond what the Panda allows: without the reflex the arm goes on.
  EXPECT_FALSE(off.reflex);
  EXPECT_GT(std::max(off.peak_tcp_speed_m_per_s / 1.7, off.peak_joint_speed_ratio), 1.0);
  ASSERT_TRUE(franka.reflex);
  EXPECT_GT(std::abs(franka.reflex->value), franka.reflex->limit_value);
  EXPECT_LT(franka.reflex->at_s, 0.3);
  // At most one tick past the limit, then held: no motion on the brakes.
  EXPECT_LT(franka.peak_joint_speed_ratio, 1.1);
  EXPECT_LT(franka.peak_tcp_speed_m_per_s, 1.1 * 1.7);
  EXPECT_EQ(franka.max_qd_after_reflex, 0.0);
  EXPECT_LT((franka.q_at_end - franka.q_after_reflex).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Reflexes, SetJointStateIsTheErrorRecovery) {
  SimbodyPanda robot;
  Vector7d qd = Vector7d::Zero();
  qd[6] = 3.0;  // beyond joint 7's 2.61 rad/s
  robot.set_joint_state(panda_parameters().q_start_rad, qd);
  robot.run_ticks(1);
  ASSERT_TRUE(robot.reflex());
  EXPECT_EQ(robot.reflex()->limit, "joint_velocity");
  EXPECT_EQ(robot.reflex()->joint, 7);
  robot.set_joint_state(panda_parameters().q_start_rad, Vector7d::Zero());
  EXPECT_FALSE(robot.reflex());
  robot.run(0.5);
  EXPECT_FALSE(robot.reflex());
  EXPECT_LT(robot.state().qd_rad_per_s.cwiseAbs().maxCoeff(), 1e-3);  // holding its pose again
}

}  // namespace
}  // namespace ilosa::control
