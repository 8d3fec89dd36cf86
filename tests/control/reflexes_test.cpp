// The Panda's reflexes in the simulated arm: every watched limit is reported by name, a broken
// limit stops the arm on its brakes, set_joint_state recovers, and `off` lets the arm go on.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "common/errors.hpp"
#include "control/external_forces.hpp"
#include "control/panda_model.hpp"
#include "control/reflexes.hpp"
#include "control/simbody_panda.hpp"
#include "hand_shove.hpp"
#include "test_support/collision_thresholds.hpp"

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
  const CollisionThresholds collision;
  const Vector7d zero = Vector7d::Zero();
  EXPECT_FALSE(check_reflex_limits(p, cartesian, collision, at_rest(), zero, 0.001));

  RobotState s = at_rest();
  s.q_rad[3] = -0.05;  // joint 4's upper limit is -0.0698
  auto r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_position");
  EXPECT_EQ(r->joint, 4);
  EXPECT_DOUBLE_EQ(r->limit_value, -0.0698);
  EXPECT_DOUBLE_EQ(r->value, -0.05);
  EXPECT_DOUBLE_EQ(r->at_s, 1.5);

  s = at_rest();
  s.qd_rad_per_s[5] = -2.9;  // the insertion's wrist: limit 2.61
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_velocity");
  EXPECT_EQ(r->joint, 6);
  EXPECT_DOUBLE_EQ(r->value, -2.9);
  s.qd_rad_per_s[5] = 2.6;  // within
  EXPECT_FALSE(check_reflex_limits(p, cartesian, collision, s, zero, 0.001));

  s = at_rest();
  s.tau_J_nm[4] = 12.5;
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_torque");
  EXPECT_EQ(r->joint, 5);

  s = at_rest();
  s.tau_J_d_nm[0] = 1.0;  // exactly the controller's 1 Nm per tick: allowed
  EXPECT_FALSE(check_reflex_limits(p, cartesian, collision, s, zero, 0.001));
  s.tau_J_d_nm[0] = 1.5;
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_torque_rate");
  EXPECT_NEAR(r->value, 1500.0, 1e-9);
  EXPECT_DOUBLE_EQ(r->limit_value, 1000.0);

  s = at_rest();
  s.V_WE.head<3>() << 1.0, 1.0, 1.0;  // 1.73 m/s
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "cartesian_translation_velocity");
  EXPECT_EQ(r->joint, 0);
  EXPECT_NEAR(r->value, 1.7320508, 1e-6);

  s = at_rest();
  s.V_WE.tail<3>() << 0.0, 2.6, 0.0;
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "cartesian_rotation_velocity");

  s = at_rest();
  s.tau_ext_nm[1] = -49.0;  // within the 50 Nm threshold
  EXPECT_FALSE(check_reflex_limits(p, cartesian, collision, s, zero, 0.001));
  s.tau_ext_nm[1] = -51.0;
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "joint_reflex");
  EXPECT_EQ(r->joint, 2);
  EXPECT_DOUBLE_EQ(r->value, -51.0);
  EXPECT_DOUBLE_EQ(r->limit_value, 50.0);

  s = at_rest();
  s.F_ext_hat_WE[2] = 55.0;  // pressing down with 55 N
  r = check_reflex_limits(p, cartesian, collision, s, zero, 0.001);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->limit, "cartesian_reflex");
  EXPECT_EQ(r->joint, 3);  // the axis Fz
  EXPECT_DOUBLE_EQ(r->value, 55.0);
  CollisionThresholds raised;
  raised.cartesian_wrench.setConstant(100.0);
  EXPECT_FALSE(check_reflex_limits(p, cartesian, raised, s, zero, 0.001));
}

TEST(Reflexes, CollisionThresholdsMustBePositive) {
  CollisionThresholds t;
  EXPECT_NO_THROW(t.validate());
  t.joint_torque_nm[3] = 0.0;
  EXPECT_THROW(t.validate(), InvalidInput);
  t = CollisionThresholds{};
  t.cartesian_wrench[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(t.validate(), InvalidInput);
}

// The external torques the simulated arm reports are those the world applies: a constant wrench
// at the TCP appears as J_WEᵀ F at the joints and as F again in the TCP estimate.
TEST(Reflexes, ExternalTorquesAreTheWorldsWrenchAtTheJoints) {
  SimbodyPandaOptions options;
  options.reflexes = ReflexMode::kOff;
  options.table.enabled = false;
  SimbodyPanda robot(options);
  Vector6d F = Vector6d::Zero();
  F << 12.0, -7.0, 20.0, 0.5, -0.3, 0.2;
  robot.add_tcp_wrench_source(
      std::make_shared<ScheduledWrench>(std::vector<ScheduledWrench::Segment>{{0.0, 10.0, F}}));
  robot.run_ticks(1);
  const RobotState& s = robot.state();
  PandaModel model(panda_parameters());
  // The sample is taken at the tick's start, where the arm still is at its initial pose.
  model.update(panda_parameters().q_start_rad, Vector7d::Zero());
  const Vector7d expected = model.J_WE().transpose() * F;
  EXPECT_LT((s.tau_ext_nm - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff())
      << s.tau_ext_nm.transpose() << " vs " << expected.transpose();
  EXPECT_LT((s.F_ext_hat_WE - F).cwiseAbs().maxCoeff(), 1e-2) << s.F_ext_hat_WE.transpose();
}

// The collision reflex: a hand that pushes the TCP with 60 N (above the authors' 50 N) stops the
// arm at once; 40 N does not.
TEST(Reflexes, APushAboveTheCollisionThresholdStopsTheArm) {
  for (double push : {40.0, 60.0}) {
    SimbodyPanda robot;
    Vector6d F = Vector6d::Zero();
    F[0] = push;
    robot.add_tcp_wrench_source(
        std::make_shared<ScheduledWrench>(std::vector<ScheduledWrench::Segment>{{0.0, 0.05, F}}));
    robot.run(0.1);
    if (push < 50.0) {
      EXPECT_FALSE(robot.reflex()) << robot.reflex()->limit;
    } else {
      ASSERT_TRUE(robot.reflex());
      EXPECT_EQ(robot.reflex()->limit, "cartesian_reflex");
      EXPECT_EQ(robot.reflex()->joint, 1);
      EXPECT_NEAR(robot.reflex()->value, 60.0, 0.5);
      EXPECT_LE(robot.reflex()->at_s, 0.0011);
    }
  }
}

// The table is a contact too: an attractor below the table drives the fingertips down onto it
// (20 N of clipped error at 400 N/m); the impact's push up (far above 50 N on the stiff table,
// though the steady press is 20 N) stops the arm with the collision
// reflex. With the thresholds raised out of reach the arm comes to rest pressing on the table.
struct TablePress {
  std::optional<Reflex> reflex;
  double lowest_tcp_z_m = 1.0;
  double final_fz_n = 0.0;
};

TablePress press_onto_table(const CollisionThresholds& thresholds) {
  SimbodyPandaOptions options;
  options.collision_thresholds = thresholds;
  SimbodyPanda robot(options);
  ImpedanceCommand command;
  command.p_WD = Eigen::Vector3d(0.45, 0.0, -0.10);
  command.stiffness << 400, 400, 400, 30, 30, 30;
  robot.set_command(command);
  TablePress out;
  for (int k = 0; k < 3000 && !robot.reflex(); ++k) {
    robot.run_ticks(1);
    out.lowest_tcp_z_m = std::min(out.lowest_tcp_z_m, robot.state().p_WE_m.z());
  }
  out.reflex = robot.reflex();
  out.final_fz_n = robot.state().F_ext_hat_WE[2];
  return out;
}

TEST(Reflexes, HittingTheTableTriggersTheCollisionReflex) {
  const TablePress franka = press_onto_table(CollisionThresholds{});
  ASSERT_TRUE(franka.reflex);
  // A collision reflex, not a speed limit: the impact on the hand (its finger sides touch
  // first, off the TCP, so the TCP estimate has every component) passes 50 N.
  EXPECT_TRUE(franka.reflex->limit == "cartesian_reflex" || franka.reflex->limit == "joint_reflex")
      << franka.reflex->limit;
  EXPECT_GT(std::abs(franka.reflex->value), franka.reflex->limit_value);
  EXPECT_GT(franka.lowest_tcp_z_m, -0.01);  // the fingertip sphere (1 cm) stays on the table

  CollisionThresholds out_of_reach;
  out_of_reach.cartesian_wrench.setConstant(1e5);
  out_of_reach.joint_torque_nm.setConstant(1e5);
  const TablePress raised = press_onto_table(out_of_reach);
  EXPECT_FALSE(raised.reflex) << raised.reflex->limit;
  // At rest on the table, pressing with about the 20 N of the clipped attractor error.
  EXPECT_GT(raised.final_fz_n, 10.0);
  EXPECT_LT(raised.final_fz_n, 30.0);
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
  // The speed limits are the subject here: a lab that raised its collision thresholds so far.
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  add_hand_shove(robot);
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
