// `ilosa train --preset reference` then `ilosa replay` against the authors' public code on
// data/reference-replay/ (its README): train on demo.csv for real (NLopt L-BFGS, 20 restarts),
// replay events.csv, compare with reference_out.csv.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/csv_table.hpp"
#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/replay.hpp"

namespace ilosa::learners {
namespace {

const std::string kData = std::string(ILOSA_SOURCE_DIR) + "/data/reference-replay/";

// The README's trained optimum: C = 5e-4, ℓ = 0.2 m on every axis, σn² = 1e-4, all on the bounds.
TEST(ReferenceReplay, TrainingFindsThePublicCodesOptimum) {
  IlosaLearner learner(learner_preset("reference"));
  const auto summary =
      learner.train(build_training_set({read_demonstration_csv(kData + "demo.csv")}, 2));
  EXPECT_TRUE(summary.optimized) << summary.message;
  const auto h = learner.attractor_kernel().hyperparameters();
  ASSERT_EQ(h.size(), 5u);
  EXPECT_NEAR(h[0].value, 5e-4, 1e-9) << h[0].name;
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(h[i].value, 0.2, 1e-6) << h[i].name;
  EXPECT_NEAR(h[4].value, 1e-4, 1e-9) << h[4].name;
}

TEST(ReferenceReplay, StabilizerGainIsTwiceThePublicCodesAlpha) {
  IlosaLearner learner(learner_preset("reference"));
  learner.train(build_training_set({read_demonstration_csv(kData + "demo.csv")}, 2));
  // The public code's gradient is twice the true one, so its α = 4741.23 is half of ours.
  EXPECT_NEAR(learner.stabilizer_gain() / 2, 4741.23, 0.01);
}

TEST(ReferenceReplay, MatchesThePublicCodeNumberForNumber) {
  IlosaLearner learner(learner_preset("reference"));
  learner.train(build_training_set({read_demonstration_csv(kData + "demo.csv")}, 2));
  const CsvTable out = replay_events(learner, CsvTable::read(kData + "events.csv"));
  const CsvTable ref = CsvTable::read(kData + "reference_out.csv");
  ASSERT_EQ(out.header(), ref.header());
  ASSERT_EQ(out.rows(), ref.rows());
  const Eigen::MatrixXd& a = out.values();
  const Eigen::MatrixXd& b = ref.values();
  double worst_attractor = 0, worst_stiffness = 0, worst_variance = 0, worst_force = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    SCOPED_TRACE("event row " + std::to_string(i));
    EXPECT_NEAR(a(i, 0), b(i, 0), 1e-9);
    for (int c = 1; c <= 3; ++c)
      worst_attractor = std::max(worst_attractor, std::abs(a(i, c) - b(i, c)));
    for (int c = 4; c <= 6; ++c)
      worst_stiffness = std::max(worst_stiffness, std::abs(a(i, c) - b(i, c)));
    worst_variance = std::max(worst_variance, std::abs(a(i, 7) - b(i, 7)));
    for (int c = 8; c <= 10; ++c) worst_force = std::max(worst_force, std::abs(a(i, c) - b(i, c)));
    for (int c = 1; c <= 3; ++c) EXPECT_NEAR(a(i, c), b(i, c), 1e-4) << "column " << c;
    for (int c = 4; c <= 6; ++c) EXPECT_NEAR(a(i, c), b(i, c), 1.0) << "column " << c;
    EXPECT_NEAR(a(i, 7), b(i, 7), 1e-6);
    for (int c = 8; c <= 10; ++c) EXPECT_NEAR(a(i, c), b(i, c), 0.05) << "column " << c;
    EXPECT_EQ(a(i, 11), b(i, 11));
    EXPECT_EQ(a(i, 12), b(i, 12));
  }
  std::printf(
      "reference replay, worst deviation: attractor %.3g m, stiffness %.3g N/m, "
      "variance %.3g, force %.3g N\n",
      worst_attractor, worst_stiffness, worst_variance, worst_force);
}

TEST(ReferenceReplay, DefaultPresetKeepsTheAttractorInsideItsLimit) {
  // The defaults differ from the public code (symmetric split, stiffness targets ≤ ΔK_max):
  // the same stream stays inside every bound.
  IlosaLearner learner(learner_preset("default"));
  learner.train(build_training_set({read_demonstration_csv(kData + "demo.csv")}, 2));
  const CsvTable out = replay_events(learner, CsvTable::read(kData + "events.csv"));
  const Eigen::MatrixXd& a = out.values();
  EXPECT_LE(a.middleCols(1, 3).cwiseAbs().maxCoeff(), 0.04 + 1e-15);
  EXPECT_GE(a.middleCols(4, 3).minCoeff(), 0);
  EXPECT_LE(learner.state().stiffness_targets.maxCoeff(), 1400);
  EXPECT_EQ(a(a.rows() - 1, 11), static_cast<double>(learner.size()));
}

}  // namespace
}  // namespace ilosa::learners
