// The learner with every registered regressor (config.regressor): with M = N inducing inputs at
// the data the sparse learners command what the exact one does; after corrections with every
// update rule each learner predicts what a learner refitted to its databases predicts; and a
// saved model of each loads into the same learner.
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "temp_files.hpp"

#include "common/errors.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "learner_fixtures.hpp"
#include "learners/model_file.hpp"

namespace ilosa::learners {
namespace {

using testing::kShortKernel;

const Eigen::Vector4d kIdentity(1, 0, 0, 0);

// The short RBF kernel's prior with a Wendland correlation of support 0.15 m, for "compact"
// (and for the exact learner it is compared with).
constexpr const char* kWendlandKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*wendland(ard,length_scale=[0.15,0.15,0.15],"
    "bounds=[0.05,0.4])+white(noise=0.0001,bounds=[0.0001,0.0005])";

LearnerConfig config_for(const std::string& regressor, int inducing = 1000) {
  LearnerConfig config =
      testing::fixed_kernel_config(regressor == "compact" ? kWendlandKernel : kShortKernel);
  config.regressor = regressor;
  config.inducing = inducing;
  if (regressor == "compact") config.nullspace_kernel = kWendlandKernel;
  return config;
}

struct Learned {
  explicit Learned(const LearnerConfig& config, int joints = 0) : learner(config) {
    learner.train(build_training_set({testing::arc_demonstration(40, joints)}, 2));
    command = learner.make_command();
  }
  IlosaLearner learner;
  Command command;
};

// Query points on, beside and away from the arc (and beyond the demonstration's end).
std::vector<Eigen::Vector3d> queries() {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 30; ++i) out.emplace_back(0.62 - 0.008 * i, 0.006 * i, 0.3 + 0.002 * (i % 4));
  return out;
}

// Saturating and alternating corrections: added points, rank-one changes with clipped rows, rows
// held at a limit and general columns (learner_test.cpp's IncrementalTargetChanges…).
void correct_many(IlosaLearner& learner, Command& command) {
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d x(0.6 - 0.002 * i, 0.0015 * i, 0.3 + 0.0005 * (i % 3));
    learner.command(x, kIdentity, command);
    const double sign = (i / 15) % 2 ? -1.0 : 1.0;
    learner.correct(x, {sign, -0.5 * sign, i % 3 ? 0.8 : -0.8}, i == 49);
  }
}

struct Tolerance {
  double distance_m, stiffness_n_per_m, variance, force_n;
};

void expect_same_commands(IlosaLearner& a, IlosaLearner& b, const Tolerance& tol,
                          const std::string& what) {
  Command ca = a.make_command(), cb = b.make_command();
  for (const auto& x : queries()) {
    a.command(x, kIdentity, ca);
    b.command(x, kIdentity, cb);
    EXPECT_LT((ca.predicted_attractor_distance_m - cb.predicted_attractor_distance_m)
                  .cwiseAbs()
                  .maxCoeff(),
              tol.distance_m)
        << what << " at " << x.transpose();
    EXPECT_LT((ca.unshaped_stiffness_n_per_m - cb.unshaped_stiffness_n_per_m).cwiseAbs().maxCoeff(),
              tol.stiffness_n_per_m)
        << what << " at " << x.transpose();
    EXPECT_LT((ca.stiffness_n_per_m - cb.stiffness_n_per_m).cwiseAbs().maxCoeff(),
              tol.stiffness_n_per_m + 1e-3)
        << what << " at " << x.transpose();
    EXPECT_NEAR(ca.variance, cb.variance, tol.variance) << what << " at " << x.transpose();
    EXPECT_LT((ca.stabilizing_force_n - cb.stabilizing_force_n).cwiseAbs().maxCoeff(), tol.force_n)
        << what << " at " << x.transpose();
    EXPECT_EQ(ca.most_correlated_sample, cb.most_correlated_sample) << what;
    ASSERT_EQ(ca.nullspace_configuration_rad.size(), cb.nullspace_configuration_rad.size());
    if (ca.nullspace_configuration_rad.size() > 0) {
      EXPECT_LT(
          (ca.nullspace_configuration_rad - cb.nullspace_configuration_rad).cwiseAbs().maxCoeff(),
          tol.distance_m * 10)
          << what;
    }
  }
}

TEST(LearnerRegressors, UnknownRegressorAndSelectionAreErrorsListingTheNames) {
  LearnerConfig config = testing::fixed_kernel_config();
  config.regressor = "sparse-vfa";
  EXPECT_THAT(
      [&] { IlosaLearner learner(config); },
      ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr(
          "regressor must be one of " + join_names(gp::regressor_names()) + ", got 'sparse-vfa'")));
  config = testing::fixed_kernel_config();
  config.inducing_selection = "random";
  EXPECT_THAT([&] { IlosaLearner learner(config); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr(
                  "inducing_selection must be one of " +
                  join_names(gp::inducing_selection_names()) + ", got 'random'")));
  config = testing::fixed_kernel_config();
  config.inducing = 0;
  EXPECT_THAT(
      [&] { IlosaLearner learner(config); },
      ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("inducing must be >= 1, got 0")));
}

TEST(LearnerRegressors, CompactWithoutACompactKernelIsAnErrorNamingTheKernel) {
  LearnerConfig config = testing::fixed_kernel_config(kShortKernel);
  config.regressor = "compact";
  IlosaLearner learner(config);
  EXPECT_THAT([&] { learner.train(build_training_set({testing::arc_demonstration()}, 2)); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("no compact support")));
}

// With M = N the subsample selection takes every sample, Z = X, and the VFE and FITC posteriors
// are the exact one (up to the K_uu jitter): the commands agree to 1e-6 of their scales.
TEST(LearnerRegressors, SparseWithInducingAtTheDataCommandsWhatTheExactLearnerDoes) {
  Learned exact(config_for("exact"), 7);
  for (const char* regressor : {"sparse-vfe", "sparse-fitc"}) {
    Learned sparse(config_for(regressor), 7);
    EXPECT_EQ(sparse.learner.policy_regressor().name(), regressor);
    EXPECT_NEAR(sparse.learner.stabilizer_gain(), exact.learner.stabilizer_gain(),
                1e-6 * exact.learner.stabilizer_gain())
        << regressor;
    // Relative to their scales (Δ_lim = 0.04 m, K_max = 2000 N/m, Σ_max = 6e-4, F_max = 20 N):
    // 1e-6, 1e-6, 1e-6, 5e-6 (the force is α ∇Σ, both from the GP).
    expect_same_commands(exact.learner, sparse.learner, {4e-8, 2e-3, 6e-10, 1e-4}, regressor);
  }
}

// The compact regressor is the exact GP of a Wendland kernel: the same mean; its variance is
// the local (support-restricted) posterior, which is never below the exact one.
TEST(LearnerRegressors, CompactHasTheMeanOfTheExactLearnerWithTheSameKernel) {
  LearnerConfig exact_config = config_for("compact");
  exact_config.regressor = "exact";
  Learned exact(exact_config);
  Learned compact(config_for("compact"));
  for (const auto& x : queries()) {
    exact.learner.command(x, kIdentity, exact.command);
    compact.learner.command(x, kIdentity, compact.command);
    EXPECT_LT((exact.command.predicted_attractor_distance_m -
               compact.command.predicted_attractor_distance_m)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-10);
    EXPECT_GE(compact.command.variance, exact.command.variance - 1e-12);
  }
}

// Every regressor × every update rule (and the clipped pseudo-inverse): the learner updated in
// place predicts what a learner refitted from its state predicts. Sparse learners use M = 12 of
// the ~38 demonstration samples here, so this is the real sparse path, with the saved Z.
TEST(LearnerRegressors, CorrectionsWithEveryRuleEqualARefit) {
  struct Rule {
    const char* name;
    bool clip;
  };
  for (const std::string& regressor : gp::regressor_names()) {
    for (const Rule rule : {Rule{"kernel-scaled", false}, Rule{"pseudo-inverse", false},
                            Rule{"pseudo-inverse", true}, Rule{"aggregate", false}}) {
      LearnerConfig config = config_for(regressor, 12);
      config.update_rule = rule.name;
      config.clip_pseudo_inverse = rule.clip;
      Learned t(config);
      correct_many(t.learner, t.command);
      const std::string what = regressor + " / " + rule.name + (rule.clip ? " (clipped)" : "");
      EXPECT_GT(t.learner.counters().modifications + t.learner.counters().additions, 40) << what;
      if (std::string(rule.name) != "aggregate") {
        EXPECT_GT(t.learner.counters().modifications, 0) << what;
      }
      EXPECT_GT(t.learner.counters().additions, 0) << what;
      IlosaLearner refit(config, t.learner.state());
      expect_same_commands(t.learner, refit, {1e-9, 1e-6, 1e-12, 1e-8}, what);
    }
  }
}

// Training maximises the regressor's objective: for sparse-vfe its bound with the inducing inputs
// the trainer chose, which the fitted learner then uses (the summary's value is the bound of
// a SparseVfe fitted with them); compact trains on the exact likelihood of its kernel.
TEST(LearnerRegressors, TrainingUsesTheRegressorsObjectiveAndItsInducingInputs) {
  for (const std::string& regressor : gp::regressor_names()) {
    LearnerConfig config = config_for(regressor, 12);
    config.optimizer = "nlopt-lbfgs";
    config.optimizer_restarts = 1;
    IlosaLearner learner(config);
    const TrainingSet data = build_training_set({testing::arc_demonstration(40)}, 2);
    const auto summary = learner.train(data);
    EXPECT_TRUE(summary.optimized) << regressor;
    EXPECT_TRUE(std::isfinite(summary.log_marginal_likelihood)) << regressor;
    const bool sparse = regressor == "sparse-vfe" || regressor == "sparse-fitc";
    ASSERT_EQ(summary.inducing_inputs.rows(), sparse ? 12 : 0) << regressor;
    EXPECT_EQ(learner.state().inducing_inputs_m, summary.inducing_inputs) << regressor;
    if (!sparse) continue;
    gp::RegressorOptions options;
    options.sparse.inducing_inputs = summary.inducing_inputs;
    options.sparse.jitter.initial_jitter = config.gp_jitter;
    const auto fitted = gp::make_regressor(regressor, options);
    fitted->fit(learner.attractor_kernel(), data.positions_m, data.attractor_targets_m);
    EXPECT_NEAR(fitted->log_marginal_likelihood(), summary.log_marginal_likelihood,
                1e-8 * std::abs(summary.log_marginal_likelihood))
        << regressor;
  }
}

TEST(LearnerRegressors, SaveLoadRoundTripsEveryRegressor) {
  for (const std::string& regressor : gp::regressor_names()) {
    LearnerConfig config = config_for(regressor, 12);
    config.update_rule = "pseudo-inverse";
    Learned t(config, 7);
    correct_many(t.learner, t.command);
    const std::string path = testing::temp_path("learner_regressor_model_" + regressor + ".json");
    save_model(t.learner, path);
    const auto loaded = load_model(path);
    EXPECT_EQ(loaded->config().regressor, regressor);
    EXPECT_EQ(loaded->config().inducing, 12);
    EXPECT_EQ(loaded->policy_regressor().name(), regressor);
    EXPECT_EQ(model_to_json(*loaded), model_to_json(t.learner)) << regressor;
    const bool sparse = regressor == "sparse-vfe" || regressor == "sparse-fitc";
    EXPECT_EQ(loaded->state().inducing_inputs_m.rows(), sparse ? 12 : 0) << regressor;
    EXPECT_EQ(loaded->state().nullspace_inducing_inputs_m.rows(), sparse ? 12 : 0) << regressor;
    expect_same_commands(t.learner, *loaded, {1e-9, 1e-6, 1e-12, 1e-8}, regressor);
  }
}

// A model file of version 1 (before the regressor keys) loads as the exact learner.
TEST(LearnerRegressors, OldModelFilesWithoutTheKeysLoadAsExact) {
  Learned t(config_for("exact"));
  nlohmann::json doc = model_to_json(t.learner);
  doc["version"] = 1;
  for (const char* key : {"regressor", "inducing", "inducing_selection"}) doc["config"].erase(key);
  const auto loaded = model_from_json(doc);
  EXPECT_EQ(loaded->config().regressor, "exact");
  EXPECT_EQ(loaded->policy_regressor().name(), "exact");
  expect_same_commands(t.learner, *loaded, {1e-12, 1e-7, 1e-15, 1e-9}, "version 1");
}

TEST(LearnerRegressors, BadInducingInputsInAModelAreErrorsNamingTheField) {
  Learned t(config_for("sparse-vfe", 12));
  nlohmann::json doc = model_to_json(t.learner);
  doc["inducing_inputs"][0] = {0.1, 0.2};
  EXPECT_THAT([&] { model_from_json(doc); },
              ::testing::ThrowsMessage<InvalidInput>(
                  ::testing::HasSubstr("inducing_inputs[0] must be an array of 3 numbers")));
}

}  // namespace
}  // namespace ilosa::learners
