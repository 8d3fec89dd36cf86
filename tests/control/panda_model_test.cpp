// The nominal Panda model against an independent DH chain, finite differences, kinetic energy
// and Simbody's own dynamics of the same arm.
#include "control/panda_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <random>

#include "control/simbody_panda.hpp"
#include "control_test_util.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::control {
namespace {

using ilosa::testing::MatricesNear;
constexpr double kPi = 3.14159265358979323846;

// Craig's modified DH: T_{i−1,i} = Rx(α) Tx(a) Rz(θ) Tz(d), rows of panda.md's table.
Eigen::Matrix4d dh(double a, double d, double alpha, double theta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double ct = std::cos(theta), st = std::sin(theta);
  Eigen::Matrix4d T;
  T << ct, -st, 0, a,                  //
      st * ca, ct * ca, -sa, -d * sa,  //
      st * sa, ct * sa, ca, d * ca,    //
      0, 0, 0, 1;
  return T;
}

Eigen::Matrix4d dh_tcp(const Vector7d& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) T = T * dh(a[i], d[i], alpha[i], q[i]);
  T = T * dh(0, 0.107, 0, 0);     // flange
  T = T * dh(0, 0, 0, -kPi / 4);  // hand
  T = T * dh(0, 0.1034, 0, 0);    // TCP
  return T;
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(PandaModel, ForwardKinematicsEqualsTheDhTableAtTenConfigurations) {
  std::mt19937_64 rng(7);
  const PandaModel model;
  for (int k = 0; k < 10; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    const Eigen::Matrix4d expected = dh_tcp(q);
    const Eigen::Isometry3d X = model.forward_kinematics(q);
    EXPECT_TRUE(MatricesNear(X.translation(), expected.block<3, 1>(0, 3), 1e-9)) << "k = " << k;
    EXPECT_TRUE(MatricesNear(X.linear(), expected.block<3, 3>(0, 0), 1e-9)) << "k = " << k;
  }
}

TEST(PandaModel, StartPoseTcpIsWhereFrankaPutsIt) {
  const PandaModel model;
  const Eigen::Isometry3d X = model.forward_kinematics(panda_parameters().q_start_rad);
  // The "ready" pose: TCP about 0.31 m in front of the base, 0.49 m up, pointing down.
  EXPECT_NEAR(X.translation().x(), 0.3069, 1e-3);
  EXPECT_NEAR(X.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(X.translation().z(), 0.4866, 1e-3);
  EXPECT_NEAR(X.linear()(2, 2), -1.0, 1e-9);
}

TEST(PandaModel, JacobianEqualsFiniteDifferencesOfForwardKinematics) {
  std::mt19937_64 rng(11);
  const PandaModel model;
  const double h = 1e-6;
  for (int k = 0; k < 10; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    Jacobian J_fd;
    for (int j = 0; j < kNumJoints; ++j) {
      Vector7d qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Eigen::Isometry3d Xp = model.forward_kinematics(qp);
      const Eigen::Isometry3d Xm = model.forward_kinematics(qm);
      J_fd.block<3, 1>(0, j) = (Xp.translation() - Xm.translation()) / (2 * h);
      J_fd.block<3, 1>(3, j) = rotation_log(Xp.linear() * Xm.linear().transpose()) / (2 * h);
    }
    EXPECT_TRUE(MatricesNear(model.jacobian(q), J_fd, 1e-8)) << "k = " << k;
  }
}

TEST(PandaModel, MassMatrixIsSymmetricPositiveDefiniteAndGivesTheKineticEnergy) {
  std::mt19937_64 rng(13);
  PandaModel model;
  const double h = 1e-6;
  for (int k = 0; k < 10; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    const Vector7d qd = testing::random_velocity(rng, 1.0);
    const Matrix7d M = model.mass_matrix_at(q);
    EXPECT_TRUE(MatricesNear(M, M.transpose(), 1e-14));
    const Eigen::SelfAdjointEigenSolver<Matrix7d> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-3) << "k = " << k;

    // Kinetic energy from each body's velocity, the velocities by differencing link frames.
    model.update(q + h * qd, qd);
    std::array<Eigen::Isometry3d, 7> Xp;
    for (int i = 0; i < 7; ++i) Xp[i] = model.X_W_link(i + 1);
    model.update(q - h * qd, qd);
    std::array<Eigen::Isometry3d, 7> Xm;
    for (int i = 0; i < 7; ++i) Xm[i] = model.X_W_link(i + 1);
    model.update(q, qd);
    double T = 0.0;
    for (int i = 0; i < 7; ++i) {
      const BodyInertia& body = i < 6 ? panda_parameters().links[i] : model.link7_with_hand();
      const Eigen::Isometry3d& X = model.X_W_link(i + 1);
      const Eigen::Vector3d v_c = (Xp[i] * body.p_com_m - Xm[i] * body.p_com_m) / (2 * h);
      const Eigen::Vector3d w = rotation_log(Xp[i].linear() * Xm[i].linear().transpose()) / (2 * h);
      const Eigen::Matrix3d I_W = X.linear() * body.I_com_kgm2 * X.linear().transpose();
      T += 0.5 * body.mass_kg * v_c.squaredNorm() + 0.5 * w.dot(I_W * w);
    }
    EXPECT_NEAR(0.5 * qd.dot(M * qd), T, 1e-7 * (1.0 + T)) << "k = " << k;
  }
}

TEST(PandaModel, InverseDynamicsIsMassMatrixCoriolisAndGravity) {
  std::mt19937_64 rng(17);
  PandaModel model;
  for (int k = 0; k < 5; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    const Vector7d qd = testing::random_velocity(rng, 1.5);
    const Vector7d qdd = testing::random_velocity(rng, 3.0);
    model.update(q, qd);
    const Vector7d expected = model.mass_matrix() * qdd + model.coriolis() + model.gravity();
    EXPECT_TRUE(MatricesNear(model.inverse_dynamics(q, qd, qdd, true), expected, 1e-10));
  }
}

TEST(PandaModel, GravityTorqueIsTheGradientOfThePotentialEnergy) {
  PandaModel model;
  auto potential = [&model](const Vector7d& q) {
    model.update(q, Vector7d::Zero());
    double V = 0.0;
    for (int i = 0; i < 7; ++i) {
      const BodyInertia& body = i < 6 ? panda_parameters().links[i] : model.link7_with_hand();
      V += body.mass_kg * 9.81 * (model.X_W_link(i + 1) * body.p_com_m).z();
    }
    return V;
  };
  std::mt19937_64 rng(29);
  const double h = 1e-6;
  for (int k = 0; k < 5; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    Vector7d dV;
    for (int j = 0; j < 7; ++j) {
      Vector7d qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      dV[j] = (potential(qp) - potential(qm)) / (2 * h);
    }
    model.update(q, Vector7d::Zero());
    EXPECT_TRUE(MatricesNear(model.gravity(), dV, 1e-7)) << "k = " << k;
  }
}

TEST(PandaModel, AgreesWithSimbodysDynamicsOfTheSameArm) {
  SimbodyPandaOptions options;
  options.joint_stops = false;
  SimbodyPanda robot(options);
  RobotModel& simbody = robot.simbody_model();
  PandaModel nominal;
  std::mt19937_64 rng(19);
  for (int k = 0; k < 10; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    const Vector7d qd = testing::random_velocity(rng, 1.5);
    nominal.update(q, qd);
    simbody.update(q, qd);
    EXPECT_TRUE(MatricesNear(simbody.X_WE().matrix(), nominal.X_WE().matrix(), 1e-12));
    EXPECT_TRUE(MatricesNear(simbody.J_WE(), nominal.J_WE(), 1e-12));
    EXPECT_TRUE(MatricesNear(simbody.mass_matrix(), nominal.mass_matrix(), 1e-12));
    EXPECT_TRUE(MatricesNear(simbody.coriolis(), nominal.coriolis(), 1e-11));
    EXPECT_TRUE(MatricesNear(simbody.gravity(), nominal.gravity(), 1e-11));
  }
}

TEST(PandaModel, KineticEnergyMatchesSimbodysBodyVelocities) {
  SimbodyPandaOptions options;
  options.joint_stops = false;
  SimbodyPanda robot(options);
  PandaModel nominal;
  std::mt19937_64 rng(23);
  for (int k = 0; k < 5; ++k) {
    const Vector7d q = testing::random_configuration(rng);
    const Vector7d qd = testing::random_velocity(rng, 1.5);
    robot.set_joint_state(q, qd);
    const double T = 0.5 * qd.dot(nominal.mass_matrix_at(q) * qd);
    EXPECT_NEAR(robot.kinetic_energy(), T, 1e-12 * (1 + T));
  }
}

TEST(BodyInertia, CombiningIsTheParallelAxisTheorem) {
  BodyInertia a;
  a.mass_kg = 2.0;
  a.p_com_m = Eigen::Vector3d(1, 0, 0);
  BodyInertia b = a;
  b.p_com_m = Eigen::Vector3d(-1, 0, 0);
  const BodyInertia c = combine_bodies(a, b);
  EXPECT_DOUBLE_EQ(c.mass_kg, 4.0);
  EXPECT_TRUE(MatricesNear(c.p_com_m, Eigen::Vector3d::Zero(), 1e-15));
  EXPECT_DOUBLE_EQ(c.I_com_kgm2(1, 1), 4.0);  // 2 · 2 · 1²
  EXPECT_DOUBLE_EQ(c.I_com_kgm2(0, 0), 0.0);
}

}  // namespace
}  // namespace ilosa::control
