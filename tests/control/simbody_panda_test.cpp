// The simulated Panda: energy, gravity compensation, the impedance step response, limits and
// bad commands, the null space, teaching, disturbances.
#include "control/simbody_panda.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "common/errors.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::control {
namespace {

using ilosa::testing::MatricesNear;

struct EnergyRun {
  double max_error_j = 0.0;  // max |E(t) − E(0)|
  double peak_kinetic_j = 0.0;
  double max_qd_rad_per_s = 0.0;
};

// Passive arm: no controller, stops, friction, table or reflexes (the bare dynamics).
EnergyRun passive_energy(bool gravity, const Vector7d& q0, const Vector7d& qd0, int substeps,
                         double seconds) {
  SimbodyPandaOptions options;
  options.controller_enabled = false;
  options.joint_stops = false;
  options.joint_friction = false;
  options.table.enabled = false;
  options.reflexes = ReflexMode::kOff;
  options.gravity = gravity;
  options.substeps = substeps;
  SimbodyPanda robot(options);
  robot.set_joint_state(q0, qd0);
  const double E0 = robot.total_energy();
  EnergyRun r;
  const long ticks = std::lround(seconds / options.control_period_s);
  for (long k = 0; k < ticks; ++k) {
    robot.run_ticks(1);
    r.max_error_j = std::max(r.max_error_j, std::abs(robot.total_energy() - E0));
    r.peak_kinetic_j = std::max(r.peak_kinetic_j, robot.kinetic_energy());
    r.max_qd_rad_per_s =
        std::max(r.max_qd_rad_per_s, robot.state().qd_rad_per_s.cwiseAbs().maxCoeff());
  }
  return r;
}

const Vector7d kSwing = (Vector7d() << 0.3, -0.2, 0.4, 0.3, -0.5, 0.4, 0.6).finished();

TEST(SimbodyPanda, PassiveArmConservesEnergyAtRobotSpeeds) {
  // Without gravity, spinning at up to 0.6 rad/s per joint; with gravity, released near hanging
  // straight down (q2 = π, beyond the stop that is switched off): the light wrist links still
  // whirl up to ~20 rad/s.
  const EnergyRun spin = passive_energy(false, panda_parameters().q_start_rad, kSwing, 1, 2.0);
  Vector7d hanging = Vector7d::Zero();
  hanging[1] = 3.14159265358979;
  hanging[3] = -0.3;
  const EnergyRun pendulum = passive_energy(true, hanging, 0.5 * kSwing, 1, 2.0);
  std::printf(
      "energy over 2 s at h = 1 ms: spinning |dE| = %.3g J (peak kinetic %.3g J, "
      "|qd| <= %.2f rad/s); pendulum |dE| = %.3g J (peak kinetic %.3g J, |qd| <= %.2f)\n",
      spin.max_error_j, spin.peak_kinetic_j, spin.max_qd_rad_per_s, pendulum.max_error_j,
      pendulum.peak_kinetic_j, pendulum.max_qd_rad_per_s);
  // Stated tolerances over 2 s: 0.5 % of the peak kinetic energy spinning, 2 % swinging.
  EXPECT_LT(spin.max_error_j, 5e-3 * spin.peak_kinetic_j);
  EXPECT_LT(pendulum.max_error_j, 2e-2 * pendulum.peak_kinetic_j);
}

TEST(SimbodyPanda, PassiveFallEnergyErrorIsFirstOrderInTheStep) {
  // Released from the start pose the unstopped arm tumbles with joints up to ~80 rad/s (30 times
  // the Panda's limit): the worst case for a 1 ms explicit step. Semi-implicit Euler keeps the
  // error bounded (symplectic) and first order in h.
  const Vector7d q0 = panda_parameters().q_start_rad;
  const EnergyRun h1 = passive_energy(true, q0, kSwing, 1, 2.0);
  const EnergyRun h4 = passive_energy(true, q0, kSwing, 4, 2.0);
  std::printf(
      "tumbling arm over 2 s: |dE| = %.3g J at h = 1 ms, %.3g J at h = 0.25 ms (peak "
      "kinetic %.3g J, |qd| <= %.0f rad/s)\n",
      h1.max_error_j, h4.max_error_j, h1.peak_kinetic_j, h1.max_qd_rad_per_s);
  EXPECT_LT(h1.max_error_j, 0.2 * h1.peak_kinetic_j);  // stated worst-case tolerance
  EXPECT_LT(h4.max_error_j, 0.4 * h1.max_error_j);     // at least first order
}

TEST(SimbodyPanda, GravityCompensationHoldsAPose) {
  SimbodyPanda robot;
  robot.set_mode(ControlMode::kKinesthetic);
  const Eigen::Vector3d p0 = robot.state().p_WE_m;
  robot.run(5.0);
  const double drift = (robot.state().p_WE_m - p0).norm();
  std::printf("gravity compensation only: TCP drift %.3g m over 5 s\n", drift);
  EXPECT_LE(drift, 1e-3);
}

struct StepResult {
  double overshoot = 0.0;   // fraction of the step
  double settling_s = 0.0;  // last time outside 2 % of the step
  double final_error_m = 0.0;
  double max_torque_step_nm = 0.0;
  bool finite = true;
};

StepResult step_response(DampingMode damping, const Eigen::Vector3d& step_m, double seconds) {
  SimbodyPandaOptions options;
  options.controller.damping = damping;
  SimbodyPanda robot(options);
  ImpedanceCommand command = robot.command();
  command.stiffness.head<3>().setConstant(600.0);
  const Eigen::Vector3d p0 = robot.state().p_WE_m;
  command.p_WD = p0 + step_m;
  robot.set_command(command);
  StepResult r;
  const Eigen::Vector3d dir = step_m.normalized();
  Vector7d tau_prev = robot.controller_output().tau_d_nm;
  const long ticks = std::lround(seconds / options.control_period_s);
  for (long k = 0; k < ticks; ++k) {
    robot.run_ticks(1);
    const RobotState& s = robot.state();
    const Vector7d& tau = robot.controller_output().tau_d_nm;
    r.finite = r.finite && s.tau_J_nm.allFinite() && tau.allFinite();
    r.max_torque_step_nm = std::max(r.max_torque_step_nm, (tau - tau_prev).cwiseAbs().maxCoeff());
    tau_prev = tau;
    const double progress = (s.p_WE_m - p0).dot(dir) / step_m.norm();
    r.overshoot = std::max(r.overshoot, progress - 1.0);
    if ((s.p_WE_m - command.p_WD).norm() > 0.02 * step_m.norm()) r.settling_s = s.time_s;
  }
  r.final_error_m = (robot.state().p_WE_m - command.p_WD).norm();
  return r;
}

TEST(SimbodyPanda, ImpedanceStepResponseAt600NPerMSettles) {
  const StepResult r = step_response(DampingMode::kUnitMass, Eigen::Vector3d(0, 0.04, 0), 3.0);
  std::printf(
      "step 4 cm in y at K = 600 N/m, D = 2 sqrt(K): overshoot %.1f %%, settling (2 %%) "
      "%.3f s, final error %.3g m, max torque step %.4f Nm/ms\n",
      100 * r.overshoot, r.settling_s, r.final_error_m, r.max_torque_step_nm);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.overshoot, 0.30);
  EXPECT_LT(r.settling_s, 2.0);
  EXPECT_LT(r.final_error_m, 1e-3);
  EXPECT_LE(r.max_torque_step_nm, 1.0 + 1e-9);
}

TEST(SimbodyPanda, CriticalInertiaDampingStepHasLessOvershoot) {
  const StepResult unit = step_response(DampingMode::kUnitMass, Eigen::Vector3d(0.04, 0, 0), 2.0);
  const StepResult crit =
      step_response(DampingMode::kCriticalInertia, Eigen::Vector3d(0.04, 0, 0), 2.0);
  std::printf(
      "step 4 cm in x: overshoot %.1f %% (2 sqrt(K)) vs %.1f %% (critical in Lambda), "
      "settling %.3f s vs %.3f s\n",
      100 * unit.overshoot, 100 * crit.overshoot, unit.settling_s, crit.settling_s);
  EXPECT_TRUE(crit.finite);
  EXPECT_LT(crit.overshoot, unit.overshoot);
  EXPECT_LT(crit.overshoot, 0.05);
  EXPECT_LE(crit.max_torque_step_nm, 1.0 + 1e-9);
}

TEST(SimbodyPanda, AttractorJumpOfOneMetreGivesBoundedTorques) {
  SimbodyPanda robot;
  ImpedanceCommand command = robot.command();
  command.p_WD += Eigen::Vector3d(1.0, 0.0, 0.0);
  robot.set_command(command);
  const Vector7d& tau_max = panda_parameters().tau_max_nm;
  Vector7d tau_prev = robot.controller_output().tau_d_nm;
  for (int k = 0; k < 1000; ++k) {
    robot.run_ticks(1);
    const Vector7d& tau = robot.state().tau_J_nm;
    ASSERT_TRUE(tau.allFinite()) << "tick " << k;
    ASSERT_TRUE((tau.cwiseAbs().array() <= tau_max.array()).all()) << "tick " << k;
    const Vector7d& tau_d = robot.controller_output().tau_d_nm;
    ASSERT_LE((tau_d - tau_prev).cwiseAbs().maxCoeff(), 1.0 + 1e-9) << "tick " << k;
    tau_prev = tau_d;
  }
  EXPECT_TRUE(robot.controller_output().error_clipped);  // the robot says why it is slow
  // The clipped spring pulls it along x, at most K · 0.05 m = 30 N.
  EXPECT_GT(robot.state().p_WE_m.x(), 0.35);
}

TEST(SimbodyPanda, NanCommandIsRejectedWithAClearErrorAndTorquesStayFinite) {
  SimbodyPanda robot;
  robot.run(0.1);
  ImpedanceCommand bad = robot.command();
  bad.p_WD.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { robot.set_command(bad); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("p_WD")));
  bad = robot.command();
  bad.q_ns_rad[2] = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { robot.set_command(bad); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("q_ns_rad")));
  robot.run(0.5);
  EXPECT_TRUE(robot.state().tau_J_nm.allFinite());
  EXPECT_TRUE(robot.state().p_WE_m.allFinite());
}

// A null-space reference with the same TCP pose: walk along the kernel of J and correct the
// pose with Gauss–Newton steps (a demonstration's joint configuration is of this kind).
Vector7d self_motion(const Vector7d& q0, double distance_rad) {
  PandaModel model;
  const Eigen::Isometry3d X0 = model.forward_kinematics(q0);
  Vector7d q = q0;
  Vector7d previous = Vector7d::Zero();
  const int steps = 500;
  for (int k = 0; k < steps; ++k) {
    const Jacobian J = model.jacobian(q);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    Vector7d n = svd.matrixV().col(6);
    if ((k == 0 && n[0] < 0.0) || (k > 0 && n.dot(previous) < 0.0)) n = -n;
    previous = n;
    q += (distance_rad / steps) * n;
    for (int it = 0; it < 3; ++it) {
      const Eigen::Isometry3d X = model.forward_kinematics(q);
      const Eigen::AngleAxisd dR(X.linear() * X0.linear().transpose());
      Vector6d e;
      e.head<3>() = X.translation() - X0.translation();
      e.tail<3>() = dR.angle() * dR.axis();
      const Jacobian Jq = model.jacobian(q);
      q -= Jq.transpose() * (Jq * Jq.transpose()).ldlt().solve(e);
    }
  }
  return q;
}

TEST(SimbodyPanda, NullSpaceMovesTheElbowWhileTheTcpStays) {
  SimbodyPanda robot;
  const Eigen::Vector3d p0 = robot.state().p_WE_m;
  PandaModel model;
  model.update(robot.state().q_rad, Vector7d::Zero());
  const Eigen::Vector3d elbow0 = model.X_W_link(4).translation();
  const Vector7d q0 = robot.state().q_rad;
  const Vector7d q1 = self_motion(q0, 0.6);
  ASSERT_LT((model.forward_kinematics(q1).translation() - p0).norm(), 1e-12);
  ImpedanceCommand command = robot.command();  // K = 600 N/m, 30 Nm/rad
  command.k_ns_nm_per_rad = 10.0;
  // The policy moves the reference over 1 s (smoothstep), as a 100 Hz null-space policy would.
  const PolicyCallback policy = [&](const RobotState& s, Robot& r) {
    double a = std::min(s.time_s / 1.0, 1.0);
    a = a * a * (3.0 - 2.0 * a);
    command.q_ns_rad = q0 + a * (q1 - q0);
    r.set_command(command);
  };
  double max_tcp = 0.0;
  for (int k = 0; k < 3000; ++k) {
    robot.run_ticks(1, policy);
    max_tcp = std::max(max_tcp, (robot.state().p_WE_m - p0).norm());
  }
  model.update(robot.state().q_rad, Vector7d::Zero());
  const double elbow = (model.X_W_link(4).translation() - elbow0).norm();
  std::printf("null space: elbow moved %.3f m, TCP at most %.3g m from its start\n", elbow,
              max_tcp);
  EXPECT_GT(elbow, 0.05);
  EXPECT_LE(max_tcp, 1e-3);
  EXPECT_LT((robot.state().q_rad - q1).norm(), 0.02);
}

TEST(SimbodyPanda, KinestheticTeachingFollowsTheTeachersHand) {
  SimbodyPanda robot;
  robot.set_mode(ControlMode::kKinesthetic);
  const Eigen::Vector3d p0 = robot.state().p_WE_m;
  // The hand pulls the TCP 10 cm along y over 2 s.
  auto target = [p0](double t) {
    return Eigen::Vector3d(p0 + Eigen::Vector3d(0, 0.1 * std::min(t / 2.0, 1.0), 0));
  };
  robot.add_tcp_wrench_source(std::make_shared<TeacherHand>(target, TeacherHand::Options{}));
  robot.run(3.0);
  const Eigen::Vector3d p = robot.state().p_WE_m;
  std::printf("kinesthetic: TCP %.4f m from the hand's target after 3 s\n",
              (p - target(3.0)).norm());
  EXPECT_LT((p - target(3.0)).norm(), 0.02);
  EXPECT_TRUE(robot.state().has_external_wrench);
}

TEST(SimbodyPanda, RandomPushesDisplaceTheTcpBoundedlyAndItReturns) {
  SimbodyPanda robot;
  const Eigen::Vector3d p0 = robot.state().p_WE_m;
  RandomForceDisturbance::Options pushes;
  pushes.seed = 5;
  pushes.end_s = 2.0;
  robot.add_tcp_wrench_source(std::make_shared<RandomForceDisturbance>(pushes));
  double max_dev = 0.0;
  double max_force = 0.0;
  for (int k = 0; k < 3000; ++k) {
    robot.run_ticks(1);
    max_dev = std::max(max_dev, (robot.state().p_WE_m - p0).norm());
    max_force = std::max(max_force, robot.state().F_ext_WE.head<3>().norm());
  }
  std::printf("random pushes N(10, 5) N: max force %.1f N, max TCP deviation %.3f m\n", max_force,
              max_dev);
  EXPECT_GT(max_dev, 0.01);
  EXPECT_LT(max_dev, 0.2);
  EXPECT_LT((robot.state().p_WE_m - p0).norm(), 2e-3);
}

TEST(SimbodyPanda, JointStopsKeepAFallingArmNearItsLimits) {
  SimbodyPandaOptions options;
  options.controller_enabled = false;
  SimbodyPanda robot(options);
  const PandaParameters& p = panda_parameters();
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    robot.run_ticks(1);
    const Vector7d& q = robot.state().q_rad;
    worst = std::max(worst, (q - p.q_max_rad).maxCoeff());
    worst = std::max(worst, (p.q_min_rad - q).maxCoeff());
  }
  std::printf("falling arm: worst stop penetration %.4f rad\n", worst);
  EXPECT_LT(worst, 0.1);
}

TEST(SimbodyPanda, FrictionDissipatesEnergy) {
  auto energy_loss = [](bool friction) {
    SimbodyPandaOptions options;
    options.controller_enabled = false;
    options.joint_stops = false;
    options.gravity = false;
    options.joint_friction = friction;
    SimbodyPanda robot(options);
    robot.set_joint_state(panda_parameters().q_start_rad, Vector7d::Constant(0.5));
    const double E0 = robot.total_energy();
    robot.run(0.5);
    return E0 - robot.total_energy();
  };
  const double without = energy_loss(false);
  const double with = energy_loss(true);
  EXPECT_LT(std::abs(without), 2e-3);
  EXPECT_GT(with, 0.05);
}

TEST(SimbodyPanda, PolicyRunsAtOneHundredHertz) {
  SimbodyPanda robot;
  int calls = 0;
  double last_t = -1.0;
  robot.run(1.0, [&](const RobotState& s, Robot&) {
    ++calls;
    if (last_t >= 0.0) {
      EXPECT_NEAR(s.time_s - last_t, 0.01, 1e-12);
    }
    last_t = s.time_s;
  });
  EXPECT_EQ(calls, 100);
  EXPECT_NEAR(robot.state().time_s, 1.0, 1e-12);
}

TEST(SimbodyPanda, SimbodyControllerModelGivesTheSameMotion) {
  auto run = [](ControllerModel model) {
    SimbodyPandaOptions options;
    options.controller_model = model;
    SimbodyPanda robot(options);
    ImpedanceCommand command = robot.command();
    command.p_WD += Eigen::Vector3d(0.02, -0.03, 0.01);
    robot.set_command(command);
    robot.run(0.5);
    return robot.state().q_rad;
  };
  EXPECT_TRUE(MatricesNear(run(ControllerModel::kSimbody), run(ControllerModel::kNominal), 1e-9));
}

TEST(SimbodyPandaOptions, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_NO_THROW(SimbodyPandaOptions{}.validate());
  SimbodyPandaOptions options;
  options.substeps = 0;
  EXPECT_THAT([&] { options.validate(); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("substeps")));
  SimbodyPanda robot;
  EXPECT_THAT([&] { robot.set_gripper_width(0.2); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("gripper width")));
}

TEST(SimbodyPanda, GripperMovesAtItsSpeedToTheCommandedWidth) {
  SimbodyPanda robot;
  robot.set_gripper_width(0.03);
  robot.run(0.5);
  EXPECT_NEAR(robot.state().gripper_width_m, 0.08 - 0.025, 1e-9);
  robot.run(1.0);
  EXPECT_NEAR(robot.state().gripper_width_m, 0.03, 1e-12);
}

}  // namespace
}  // namespace ilosa::control
