// The learner's §4 loop: training data, the θ test, the update rules on the GP, clipping,
// goal labelling, counters, the stabiliser bound and the null-space GP.
#include <cmath>
#include <cstdio>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "gp/exact_gp.hpp"
#include "kernels/kernel_registry.hpp"
#include "learner_fixtures.hpp"

namespace ilosa::learners {
namespace {

using testing::arc_demonstration;
using testing::fixed_kernel_config;
using testing::kShortKernel;

TEST(TrainingSet, AttractorTargetsLookSSamplesAhead) {
  const Demonstration d = arc_demonstration(10);
  const TrainingSet set = build_training_set({d, arc_demonstration(6)}, 2);
  ASSERT_EQ(set.positions_m.rows(), 16);
  for (int i = 0; i < 8; ++i)
    EXPECT_TRUE(
        set.attractor_targets_m.row(i).isApprox(d.positions_m.row(i + 2) - d.positions_m.row(i)));
  // The last two samples of each demonstration point to its final sample.
  EXPECT_TRUE(set.attractor_targets_m.row(8).isApprox(d.positions_m.row(9) - d.positions_m.row(8)));
  EXPECT_EQ(set.attractor_targets_m.row(9).norm(), 0);
  EXPECT_EQ(set.attractor_targets_m.row(15).norm(), 0);
  EXPECT_EQ(set.stiffness_targets.norm(), 0);
  EXPECT_EQ(set.gripper_width_m(3), d.gripper_width_m(3));
  EXPECT_EQ(set.nullspace_positions_m.rows(), 0);
}

TEST(TrainingSet, RejectsBadDemonstrations) {
  Demonstration d = arc_demonstration(10);
  EXPECT_THROW(build_training_set({arc_demonstration(2)}, 2), InvalidInput);  // ≤ s samples
  d.positions_m(3, 1) = std::nan("");
  EXPECT_THROW(build_training_set({d}, 2), InvalidInput);
  d = arc_demonstration(10);
  d.time_s(4) = d.time_s(3);
  EXPECT_THROW(build_training_set({d}, 2), InvalidInput);
  EXPECT_THROW(build_training_set({arc_demonstration(10, 7), arc_demonstration(10)}, 2),
               InvalidInput);
  EXPECT_THROW(build_training_set({}, 2), InvalidInput);
}

// Refused when the learner is built from its config, before any training.
TEST(Training, UnknownOptimizerIsAnErrorNamingIt) {
  LearnerConfig config;
  config.optimizer = "simplex-of-doom";
  try {
    IlosaLearner learner(config);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("optimizer must be one of"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("simplex-of-doom"));
  }
}

TEST(Training, EveryBackendRaisesTheLikelihoodAndTheStiffnessGpSharesTheKernel) {
  const TrainingSet data = build_training_set({arc_demonstration()}, 2);
  IlosaLearner fixed(fixed_kernel_config("ilosa"));  // the preset's initial θ, not trained
  const double initial = fixed.train(data).log_marginal_likelihood;
  for (const char* backend : {"nlopt-lbfgs", "ceres-lbfgs"}) {
    LearnerConfig config;
    config.optimizer = backend;
    config.optimizer_restarts = 3;
    IlosaLearner learner(config);
    const auto summary = learner.train(data);
    EXPECT_TRUE(summary.optimized) << backend;
    EXPECT_GT(summary.log_marginal_likelihood, initial) << backend << ": " << summary.message;
    // The trained kernel is the one saved (and so the stiffness GP's, which shares the GP).
    EXPECT_EQ(learner.state().attractor_kernel_spec, learner.attractor_kernel().to_string());
  }
}

struct Trained {
  explicit Trained(LearnerConfig config, int joints = 0) : learner(config) {
    learner.train(build_training_set({arc_demonstration(40, joints)}, 2));
    command = learner.make_command();
  }
  IlosaLearner learner;
  Command command;
};

const Eigen::Vector4d kIdentity(1, 0, 0, 0);

TEST(Learner, CommandClipsAndStaysInBounds) {
  Trained t(fixed_kernel_config(kShortKernel));
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d x(0.2 + 0.003 * i, -0.1 + 0.002 * i, 0.25 + 0.0005 * i);
    t.learner.command(x, kIdentity, t.command);
    const auto& c = t.command;
    const auto& cfg = t.learner.config();
    EXPECT_LE(c.predicted_attractor_distance_m.cwiseAbs().maxCoeff(),
              cfg.attractor_distance_limit_m);
    EXPECT_LE(c.attractor_distance_m.cwiseAbs().maxCoeff(), cfg.attractor_distance_limit_m + 1e-15);
    EXPECT_GE(c.unshaped_stiffness_n_per_m.minCoeff(), cfg.min_stiffness_n_per_m);
    EXPECT_LE(c.unshaped_stiffness_n_per_m.maxCoeff(), cfg.max_stiffness_n_per_m);
    EXPECT_GE(c.stiffness_n_per_m.minCoeff(), 0);
    EXPECT_LE(c.variance, c.prior_variance * (1 + 1e-12));
    EXPECT_NEAR(c.orientation.norm(), 1, 1e-12);
    EXPECT_TRUE(c.attractor_position_m.isApprox(x + c.attractor_distance_m));
  }
}

TEST(Learner, FarFromTheDataTheRobotGoesLimp) {
  Trained t(fixed_kernel_config(kShortKernel));
  t.learner.command({2.0, 2.0, 2.0}, kIdentity, t.command);
  EXPECT_NEAR(t.command.variance / t.command.prior_variance, 1.0, 1e-9);
  EXPECT_LT(t.command.stiffness_n_per_m.maxCoeff(), 1e-3);
  EXPECT_LT(t.command.rotational_stiffness_nm_per_rad, 1e-6);
}

TEST(Learner, AddsAPointExactlyWhenTheThetaTestSaysSo) {
  for (const char* rule : {"kernel-scaled", "pseudo-inverse"}) {
    LearnerConfig config = fixed_kernel_config(kShortKernel);
    config.update_rule = rule;
    Trained t(config);
    int added = 0, modified = 0;
    for (int i = 0; i < 60; ++i) {
      // Walk away from the arc: certain first, uncertain later.
      const Eigen::Vector3d x(0.6 + 0.004 * i, 0.0, 0.3 + 0.002 * i);
      t.learner.command(x, kIdentity, t.command);
      const double noise = t.command.prior_variance - t.learner.attractor_kernel().prior_variance();
      const bool uncertain = (t.command.variance - noise) / (t.command.prior_variance - noise) >
                             config.add_point_threshold;
      const Eigen::Index before = t.learner.size();
      const CorrectionResult r = t.learner.correct(x, {0.3, 0, 0}, false);
      ASSERT_TRUE(r.feedback);
      EXPECT_EQ(r.added_point, uncertain) << rule << " step " << i;
      EXPECT_EQ(r.modified_existing, !uncertain);
      EXPECT_EQ(t.learner.size(), before + (uncertain ? 1 : 0));
      added += r.added_point;
      modified += r.modified_existing;
    }
    EXPECT_GT(added, 0) << rule;
    EXPECT_GT(modified, 0) << rule;
    EXPECT_EQ(t.learner.counters().additions, added);
    EXPECT_EQ(t.learner.counters().modifications, modified);
    EXPECT_NEAR(t.learner.counters().data_efficiency(), modified / 60.0, 1e-15);
    EXPECT_NEAR(t.learner.counters().feedback_time_s(100), 0.6, 1e-15);
  }
}

TEST(Learner, NoFeedbackInsideTheDeadBand) {
  Trained t(fixed_kernel_config());
  const Eigen::Vector3d x(0.6, 0.0, 0.3);
  t.learner.command(x, kIdentity, t.command);
  const CorrectionResult r = t.learner.correct(x, {0.05, -0.04, 0}, false);
  EXPECT_FALSE(r.feedback || r.added_point || r.modified_existing);
  EXPECT_EQ(t.learner.counters().feedback_steps, 0);
}

TEST(Learner, PseudoInverseMovesTheMeanByExactlyEpsilon) {
  LearnerConfig config = fixed_kernel_config(kShortKernel);
  config.update_rule = "pseudo-inverse";
  Trained t(config);
  const Eigen::Vector3d x =
      arc_demonstration(40).positions_m.row(17).transpose() + Eigen::Vector3d(0.004, -0.003, 0.002);
  t.learner.command(x, kIdentity, t.command);
  const Eigen::Vector3d before = t.command.predicted_attractor_distance_m;
  const CorrectionResult r = t.learner.correct(x, {0.1, 0, -0.2}, false);
  ASSERT_TRUE(r.modified_existing);
  const Eigen::Vector3d epsilon = r.increments.attractor_distance_m;
  ASSERT_GT(epsilon.norm(), 0);
  t.learner.command(x, kIdentity, t.command);
  EXPECT_LT((t.command.predicted_attractor_distance_m - before - epsilon).cwiseAbs().maxCoeff(),
            1e-10);
}

TEST(Learner, PseudoInverseStaysExactAfterAddedPoints) {
  // The posterior weights grow with the database by the same block update as the GP.
  LearnerConfig config = fixed_kernel_config(kShortKernel);
  config.update_rule = "pseudo-inverse";
  Trained t(config);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d far(0.9 + 0.08 * i, 0.1, 0.3);
    ASSERT_TRUE(t.learner.correct(far, {0.2, 0, 0}, false).added_point);
  }
  EXPECT_EQ(t.learner.size(), 45);
  const Eigen::Vector3d x(0.99, 0.1, 0.3);  // next to an added point: certain now
  t.learner.command(x, kIdentity, t.command);
  const Eigen::Vector3d before = t.command.predicted_attractor_distance_m;
  const CorrectionResult r = t.learner.correct(x, {-0.1, 0.1, 0}, false);
  ASSERT_TRUE(r.modified_existing);
  t.learner.command(x, kIdentity, t.command);
  EXPECT_LT((t.command.predicted_attractor_distance_m - before - r.increments.attractor_distance_m)
                .cwiseAbs()
                .maxCoeff(),
            1e-10);
}

TEST(Learner, CorrectWithoutAPrecedingCommandPredictsItself) {
  Trained a(fixed_kernel_config(kShortKernel)), b(fixed_kernel_config(kShortKernel));
  const Eigen::Vector3d x(0.6, 0.01, 0.3), elsewhere(0.4, 0.2, 0.3);
  a.learner.command(elsewhere, kIdentity, a.command);  // a stale prediction at another x
  b.learner.command(x, kIdentity, b.command);
  const CorrectionResult ra = a.learner.correct(x, {0.3, 0, -0.2}, false);
  const CorrectionResult rb = b.learner.correct(x, {0.3, 0, -0.2}, false);
  EXPECT_EQ(ra.increments.attractor_distance_m, rb.increments.attractor_distance_m);
  EXPECT_EQ(ra.modified_existing, rb.modified_existing);
  EXPECT_EQ(a.learner.state().attractor_targets_m, b.learner.state().attractor_targets_m);
}

TEST(Learner, TargetsStayInsideTheirLimits) {
  for (const char* rule : {"kernel-scaled", "pseudo-inverse", "aggregate"}) {
    LearnerConfig config = fixed_kernel_config(kShortKernel);
    config.update_rule = rule;
    Trained t(config);
    for (int i = 0; i < 80; ++i) {
      const Eigen::Vector3d x(0.6 - 0.001 * i, 0.001 * i, 0.3);
      t.learner.command(x, kIdentity, t.command);
      t.learner.correct(x, {1.0, -1.0, i % 2 ? 1.0 : -1.0}, false);
    }
    const LearnerState s = t.learner.state();
    EXPECT_LE(s.attractor_targets_m.cwiseAbs().maxCoeff(), config.attractor_distance_limit_m)
        << rule;
    EXPECT_GE(s.stiffness_targets.minCoeff(), config.min_stiffness_target_n_per_m) << rule;
    EXPECT_LE(s.stiffness_targets.maxCoeff(), config.max_stiffness_target_n_per_m) << rule;
    EXPECT_GT(s.stiffness_targets.maxCoeff(), 0) << rule;  // the large inputs became stiffness
  }
}

TEST(Learner, IncrementalTargetChangesEqualARefitAfterClipping) {
  // Saturating corrections exercise every way change_targets describes a column (rank-one with
  // clipped rows, only the changed rows, a general column through K⁻¹): the GP updated in place
  // must predict what a GP refitted to the same databases predicts.
  for (const char* rule : {"kernel-scaled", "pseudo-inverse"}) {
    LearnerConfig config = fixed_kernel_config(kShortKernel);
    config.update_rule = rule;
    Trained t(config);
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector3d x(0.6 - 0.001 * i, 0.001 * i, 0.3);
      t.learner.command(x, kIdentity, t.command);
      const double sign = (i / 20) % 2 ? -1.0 : 1.0;
      t.learner.correct(x, {sign, -0.5 * sign, i % 3 ? 0.8 : -0.8}, false);
    }
    IlosaLearner refit(config, t.learner.state());
    Command refit_command = refit.make_command();
    for (int i = 0; i < 40; ++i) {
      const Eigen::Vector3d x(0.62 - 0.002 * i, 0.002 * i, 0.3 + 0.001 * (i % 5));
      t.learner.command(x, kIdentity, t.command);
      refit.command(x, kIdentity, refit_command);
      EXPECT_LT(
          (t.command.predicted_attractor_distance_m - refit_command.predicted_attractor_distance_m)
              .cwiseAbs()
              .maxCoeff(),
          1e-9)
          << rule << " at " << i;
      EXPECT_LT((t.command.unshaped_stiffness_n_per_m - refit_command.unshaped_stiffness_n_per_m)
                    .cwiseAbs()
                    .maxCoeff(),
                1e-6)
          << rule << " at " << i;
    }
  }
}

TEST(Learner, AggregateAlwaysAppends) {
  LearnerConfig config = fixed_kernel_config();
  config.update_rule = "aggregate";
  Trained t(config);
  const Eigen::Vector3d x(0.6, 0.0, 0.3);
  t.learner.command(x, kIdentity, t.command);
  const CorrectionResult r = t.learner.correct(x, {0.2, 0, 0}, false);
  EXPECT_TRUE(r.added_point);
  EXPECT_FALSE(r.modified_existing);
  EXPECT_EQ(t.learner.size(), 41);
  EXPECT_EQ(t.learner.counters().data_efficiency(), 0);
}

TEST(Learner, GoalLabelZeroesTheAttractorAndRaisesTheStiffness) {
  LearnerConfig config = fixed_kernel_config(kShortKernel);
  config.update_rule = "pseudo-inverse";
  // Unclipped targets, so that the pseudo-inverse rule reaches the goal's values exactly.
  config.min_stiffness_target_n_per_m = -1e6;
  config.max_stiffness_target_n_per_m = 1e6;
  Trained t(config);
  const Eigen::Vector3d x = arc_demonstration(40).positions_m.row(39).transpose();
  t.learner.command(x, kIdentity, t.command);
  const CorrectionResult r = t.learner.correct(x, Eigen::Vector3d::Zero(), true);
  EXPECT_TRUE(r.feedback);
  EXPECT_TRUE(
      r.increments.attractor_distance_m.isApprox(-t.command.predicted_attractor_distance_m));
  EXPECT_TRUE(r.increments.stiffness_n_per_m.isApprox(
      (config.max_stiffness_increment_n_per_m -
       t.command.predicted_stiffness_increment_n_per_m.array())
          .matrix()));
  EXPECT_EQ(t.learner.counters().goal_labels, 1);
  t.learner.command(x, kIdentity, t.command);
  EXPECT_LT(t.command.predicted_attractor_distance_m.norm(), 1e-9);
  EXPECT_NEAR(t.command.predicted_stiffness_increment_n_per_m.minCoeff(),
              config.max_stiffness_increment_n_per_m, 1e-6);
  // The reference preset ignores the goal button, as the public code does.
  LearnerConfig reference = learner_preset("reference");
  reference.attractor_kernel = kShortKernel;
  reference.optimizer = "none";
  Trained u(reference);
  EXPECT_FALSE(u.learner.correct(x, Eigen::Vector3d::Zero(), true).feedback);
}

TEST(Stabilizer, ForceNeverExceedsFmaxWhereAlphaWasChosen) {
  Trained t(fixed_kernel_config(kShortKernel));
  const double f_max = t.learner.config().max_stabilizing_force_n;
  const Eigen::MatrixXd X = t.learner.state().positions_m;
  const Eigen::VectorXd shift = kernel_length_scales(t.learner.attractor_kernel(), 3);
  double worst_shifted = 0;
  for (Eigen::Index j = 0; j < X.rows(); ++j) {
    t.learner.command(X.row(j).transpose() + shift, kIdentity, t.command);
    worst_shifted = std::max(worst_shifted, t.command.stabilizing_force_n.norm());
  }
  EXPECT_LE(worst_shifted, f_max * (1 + 1e-12));
  EXPECT_NEAR(worst_shifted, f_max, 1e-9 * f_max);  // α is the minimum: one point attains F_max
  // The maximum over a dense grid around the data, reported (α bounds the shifted points only).
  double worst_grid = 0;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j)
      for (int k = 0; k <= 8; ++k) {
        const Eigen::Vector3d x(0.3 + 0.4 * i / 40, -0.1 + 0.4 * j / 40, 0.2 + 0.2 * k / 8);
        t.learner.command(x, kIdentity, t.command);
        worst_grid = std::max(worst_grid, t.command.stabilizing_force_n.norm());
      }
  std::printf(
      "stabiliser: F_max %.3g N, max |f| at shifted samples %.6g N, on a 41x41x9 grid "
      "%.6g N (%.3g x F_max)\n",
      f_max, worst_shifted, worst_grid, worst_grid / f_max);
  EXPECT_GT(worst_grid, 0);
}

TEST(Stabilizer, ForceIsMinusAlphaTimesTheVarianceGradient) {
  // Central differences of Σ(x) against f / (−α).
  Trained t(fixed_kernel_config(kShortKernel));
  const double alpha = t.learner.stabilizer_gain();
  const double h = 1e-6;
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(0.62, 0.05, 0.33), Eigen::Vector3d(0.5, 0.15, 0.28)}) {
    t.learner.command(x, kIdentity, t.command);
    const Eigen::Vector3d gradient = -t.command.stabilizing_force_n / alpha;
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3d xp = x, xm = x;
      xp(d) += h;
      xm(d) -= h;
      t.learner.command(xp, kIdentity, t.command);
      const double vp = t.command.variance;
      t.learner.command(xm, kIdentity, t.command);
      const double vm = t.command.variance;
      EXPECT_NEAR(gradient(d), (vp - vm) / (2 * h), 1e-6 * (std::abs(gradient(d)) + 1e-3));
    }
  }
}

TEST(Stabilizer, NoneGivesNoForce) {
  LearnerConfig config = fixed_kernel_config(kShortKernel);
  config.stabilizer = "none";
  Trained t(config);
  t.learner.command({0.62, 0.05, 0.33}, kIdentity, t.command);
  EXPECT_EQ(t.command.stabilizing_force_n.norm(), 0);
}

TEST(Nullspace, ConfigurationAndModulatedStiffness) {
  LearnerConfig config = fixed_kernel_config(kShortKernel);
  config.nullspace_kernel =
      "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.05,bounds=[0.025,0.1])"
      "+white(noise=0.0001,bounds=[0.0001,0.0005])";
  Trained t(config, 7);
  ASSERT_TRUE(t.learner.has_nullspace());
  ASSERT_EQ(t.command.nullspace_configuration_rad.size(), 7);
  const Demonstration d = arc_demonstration(40, 7);
  // On the data the configuration follows the demonstration and the stiffness is near K_null.
  const Eigen::Vector3d x = d.positions_m.row(20).transpose();
  t.learner.command(x, kIdentity, t.command);
  const Eigen::Index i = t.learner.state().positions_m.rows();
  EXPECT_EQ(i, 40);
  EXPECT_GT(t.command.nullspace_stiffness_nm_per_rad, 0.5 * config.nullspace_stiffness_nm_per_rad);
  EXPECT_LE(t.command.nullspace_stiffness_nm_per_rad, config.nullspace_stiffness_nm_per_rad);
  // Far away it vanishes.
  t.learner.command({3, 3, 3}, kIdentity, t.command);
  EXPECT_LT(t.command.nullspace_stiffness_nm_per_rad, 1e-6);
  // Hand check of the mean at a database point against an exact GP on the same data.
  gp::ExactGp reference;
  reference.fit(*kernels::make_kernel(config.nullspace_kernel), d.positions_m, d.joints_rad);
  auto p = reference.make_point_prediction();
  t.learner.command(x, kIdentity, t.command);
  reference.predict_point(t.command.attractor_position_m, p);
  EXPECT_TRUE(t.command.nullspace_configuration_rad.isApprox(p.mean, 1e-12));
}

TEST(Learner, OrientationAndGripperFollowTheMostCorrelatedSample) {
  Trained t(fixed_kernel_config(kShortKernel));
  const Demonstration d = arc_demonstration(40);
  const Eigen::Vector3d x = d.positions_m.row(30).transpose();
  const Eigen::Vector4d goal = d.orientations.row(30).transpose();
  t.learner.command(x, goal, t.command);
  EXPECT_EQ(t.command.most_correlated_sample, 30);
  EXPECT_EQ(t.command.gripper_width_m, d.gripper_width_m(30));
  EXPECT_TRUE(t.command.orientation.isApprox(goal, 1e-12));
}

}  // namespace
}  // namespace ilosa::learners
