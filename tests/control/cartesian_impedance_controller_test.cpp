// The impedance law on the nominal model, without a simulation: signs, limits, filters, damping.
#include "control/cartesian_impedance_controller.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "control/panda_model.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::control {
namespace {

using ilosa::testing::MatricesNear;
using ::testing::HasSubstr;

struct Fixture {
  PandaModel model;
  Vector7d q = panda_parameters().q_start_rad;
  Vector7d qd = Vector7d::Zero();
  ImpedanceCommand command;
  Fixture() {
    model.update(q, qd);
    command.p_WD = model.X_WE().translation();
    command.Q_WD = Eigen::Quaterniond(model.X_WE().linear());
    command.q_ns_rad = q;
  }
};

TEST(CartesianImpedanceOptions, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_NO_THROW(CartesianImpedanceOptions{}.validate());
  CartesianImpedanceOptions options;
  options.stiffness_filter = 0.0;
  EXPECT_THAT([&] { options.validate(); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("stiffness_filter")));
}

TEST(OrientationError, IsHalfTheSmallRotationFromAttractorToTcp) {
  const Eigen::Quaterniond Q_WD(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d axis = Eigen::Vector3d(-1, 0.5, 0.2).normalized();
  const double theta = 1e-3;
  const Eigen::Quaterniond Q_WE = Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis)) * Q_WD;
  EXPECT_TRUE(MatricesNear(orientation_error(Q_WE, Q_WD), std::sin(theta / 2) * axis, 1e-12));
  // q and −q are the same rotation.
  Eigen::Quaterniond flipped = Q_WE;
  flipped.coeffs() *= -1;
  EXPECT_TRUE(MatricesNear(orientation_error(flipped, Q_WD), orientation_error(Q_WE, Q_WD), 1e-14));
  EXPECT_TRUE(MatricesNear(orientation_error(Q_WD, Q_WD), Eigen::Vector3d::Zero(), 1e-15));
}

TEST(DampedPseudoInverse, MatchesTheSvdFormOfFrankaRos) {
  const PandaModel model;
  const Jacobian J = model.jacobian(panda_parameters().q_start_rad);
  const double lambda = 0.2;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J.transpose(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, 7);
  for (int i = 0; i < 6; ++i) {
    const double s = svd.singularValues()[i];
    S(i, i) = s / (s * s + lambda * lambda);
  }
  const Eigen::MatrixXd expected = svd.matrixV() * S * svd.matrixU().transpose();
  EXPECT_TRUE(MatricesNear(damped_pinv_of_transpose(J, lambda), expected, 1e-12));
}

TEST(CartesianImpedanceController, AtTheAttractorAtRestOutputsOnlyGravity) {
  Fixture f;
  CartesianImpedanceController controller;
  controller.reset(f.command);
  const ControllerOutput& out = controller.compute(f.model, f.q, f.qd);
  EXPECT_TRUE(MatricesNear(out.tau_d_nm, Vector7d::Zero(), 1e-9));
  EXPECT_TRUE(MatricesNear(out.tau_total_nm, f.model.gravity(), 1e-9));
  EXPECT_EQ(out.status, ControllerStatus::kOk);
}

TEST(CartesianImpedanceController, PullsTheTcpTowardsTheAttractor) {
  Fixture f;
  CartesianImpedanceOptions options;
  options.tau_rate_max_nm_per_s.setConstant(1e9);  // see the law itself, not the rate limit
  CartesianImpedanceController controller(options);
  f.command.p_WD += Eigen::Vector3d(0.01, -0.02, 0.0);
  controller.reset(f.command);
  const ControllerOutput& out = controller.compute(f.model, f.q, f.qd);
  const Vector6d expected_F = (Vector6d() << 6.0, -12.0, 0, 0, 0, 0).finished();
  EXPECT_TRUE(MatricesNear(out.F_task_W, expected_F, 1e-9));
  EXPECT_TRUE(MatricesNear(out.tau_d_nm, f.model.J_WE().transpose() * expected_F, 1e-9));
}

TEST(CartesianImpedanceController, ClipsTheAttractorErrorAndLimitsTheTorqueRate) {
  Fixture f;
  CartesianImpedanceController controller;
  f.command.p_WD += Eigen::Vector3d(1.0, 0.0, 0.0);  // a 1 m jump
  controller.reset(f.command);
  Vector7d tau_prev = Vector7d::Zero();
  for (int k = 0; k < 200; ++k) {
    const ControllerOutput& out = controller.compute(f.model, f.q, f.qd);
    EXPECT_TRUE(out.error_clipped);
    EXPECT_NEAR(out.error[0], -0.05, 1e-12);
    EXPECT_LE((out.tau_d_nm - tau_prev).cwiseAbs().maxCoeff(), 1.0 + 1e-12);
    EXPECT_TRUE(out.tau_total_nm.allFinite());
    EXPECT_TRUE(
        (out.tau_total_nm.cwiseAbs().array() <= panda_parameters().tau_max_nm.array()).all());
    tau_prev = out.tau_d_nm;
  }
  // After the ramp the torque is the clipped spring: K · 0.05 m = 30 N along x.
  EXPECT_NEAR(controller.output().F_task_W[0], 30.0, 1e-9);
}

TEST(CartesianImpedanceController, FiltersStiffnessChanges) {
  Fixture f;
  CartesianImpedanceController controller;
  controller.reset(f.command);
  ImpedanceCommand stiffer = f.command;
  stiffer.stiffness[0] = 1600.0;
  controller.set_command(stiffer);
  controller.compute(f.model, f.q, f.qd);
  EXPECT_NEAR(controller.output().stiffness[0], 600.0 + 0.02 * 1000.0, 1e-9);
  for (int k = 0; k < 1000; ++k) controller.compute(f.model, f.q, f.qd);  // 0.98^1000 ≈ 2e-9
  EXPECT_NEAR(controller.output().stiffness[0], 1600.0, 1e-3);
}

TEST(CartesianImpedanceController, RejectsNonFiniteCommandsByName) {
  Fixture f;
  CartesianImpedanceController controller;
  controller.reset(f.command);
  ImpedanceCommand bad = f.command;
  bad.p_WD[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { controller.set_command(bad); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("p_WD")));
  bad = f.command;
  bad.stiffness[4] = -1.0;
  EXPECT_THAT([&] { controller.set_command(bad); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("stiffness")));
  bad = f.command;
  bad.Q_WD.coeffs() *= 2.0;
  EXPECT_THAT([&] { controller.set_command(bad); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("Q_WD")));
  // The previous command stays in force.
  EXPECT_TRUE(MatricesNear(controller.command().p_WD, f.command.p_WD, 0.0));
}

TEST(CartesianImpedanceController, HoldsTheLastTorqueWhenTheStateIsNotFinite) {
  Fixture f;
  CartesianImpedanceController controller;
  f.command.p_WD[2] += 0.02;
  controller.reset(f.command);
  for (int k = 0; k < 5; ++k) controller.compute(f.model, f.q, f.qd);
  const Vector7d held = controller.output().tau_d_nm;
  Vector7d q_bad = f.q;
  q_bad[3] = std::numeric_limits<double>::quiet_NaN();
  const ControllerOutput& out = controller.compute(f.model, q_bad, f.qd);
  EXPECT_EQ(out.status, ControllerStatus::kNonFiniteInput);
  EXPECT_TRUE(out.tau_total_nm.allFinite());
  EXPECT_TRUE(MatricesNear(out.tau_d_nm, held, 0.0));
}

TEST(CartesianImpedanceController, KinestheticModeHasNoStiffness) {
  Fixture f;
  CartesianImpedanceController controller;
  controller.set_mode(ControlMode::kKinesthetic);
  f.command.p_WD[0] += 0.04;
  controller.reset(f.command);
  const ControllerOutput& out = controller.compute(f.model, f.q, f.qd);
  EXPECT_TRUE(MatricesNear(out.stiffness, Vector6d::Zero(), 0.0));
  EXPECT_TRUE(MatricesNear(out.tau_total_nm, f.model.gravity(), 1e-9));
}

TEST(CartesianImpedanceController, UnitMassDampingIsTwoRootK) {
  Fixture f;
  const CartesianImpedanceController controller;
  const Vector6d K = (Vector6d() << 600, 400, 100, 30, 20, 10).finished();
  const Matrix6d D = controller.damping_matrix(f.model, K);
  EXPECT_TRUE(MatricesNear(D, Matrix6d((2.0 * K.array().sqrt()).matrix().asDiagonal()), 1e-12));
}

TEST(CartesianImpedanceController, InertiaDampingIsCriticalForEveryMode) {
  Fixture f;
  CartesianImpedanceOptions options;
  options.damping = DampingMode::kCriticalInertia;
  options.inertia_regularisation = 0.0;
  const CartesianImpedanceController controller(options);
  const Vector6d K = (Vector6d() << 600, 400, 100, 30, 20, 10).finished();
  const Matrix6d D = controller.damping_matrix(f.model, K);
  EXPECT_TRUE(MatricesNear(D, D.transpose(), 1e-9));
  // With Λ = (J M⁻¹ Jᵀ)⁻¹, the modes of Λ ẍ + D ẋ + K x = 0 solve det(λ²Λ + λD + K) = 0; critical
  // damping means D = 2 Λ^{1/2}-weighted √K: equivalently (Λ⁻¹D)² = 4 Λ⁻¹K.
  const Jacobian& J = f.model.J_WE();
  const Matrix6d Lambda = (J * f.model.mass_matrix().inverse() * J.transpose()).inverse();
  const Matrix6d A = Lambda.inverse() * D;
  const Matrix6d B = 4.0 * Lambda.inverse() * K.asDiagonal();
  EXPECT_TRUE(MatricesNear(A * A, B, 1e-6 * B.norm()));
}

}  // namespace
}  // namespace ilosa::control
