// command() runs in the control loop: once sized by make_command(), it must not touch the heap.
// Counts calls to malloc by interposing it in this executable (as tests/gp does); skipped under
// AddressSanitizer, which replaces malloc itself.
#include <atomic>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "learner_fixtures.hpp"

#include "test_support/malloc_counter.hpp"

namespace ilosa::learners {
namespace {

TEST(Command, AllocatesNothingInSteadyState) {
  if (ILOSA_UNDER_ASAN) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  for (const char* rule : {"kernel-scaled", "pseudo-inverse"}) {
    LearnerConfig config = testing::fixed_kernel_config(testing::kShortKernel);
    config.update_rule = rule;
    IlosaLearner learner(config);
    learner.train(build_training_set({testing::arc_demonstration(60, 7)}, 2));
    Command command = learner.make_command();
    const Eigen::Vector4d q(1, 0, 0, 0);
    const Eigen::Vector3d x(0.55, 0.12, 0.31);
    learner.command(x, q, command);  // sizes the kernels' scratch
    // A correction on the data changes targets but not the database size.
    ASSERT_TRUE(learner.correct(x, {0.2, 0, 0}, false).modified_existing);
    const long before = malloc_calls.load();
    for (int i = 0; i < 100; ++i) {
      learner.command(x + Eigen::Vector3d(0.001 * i, 0, 0), q, command);
    }
    EXPECT_EQ(malloc_calls.load() - before, 0) << rule;
    // The counter works: training allocates.
    learner.train(build_training_set({testing::arc_demonstration(60, 7)}, 2));
    EXPECT_GT(malloc_calls.load() - before, 0);
  }
}

// The same for every regressor the learner can hold (compact: a Wendland kernel).
TEST(Command, AllocatesNothingInSteadyStateWithEveryRegressor) {
  if (ILOSA_UNDER_ASAN) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  const char* wendland =
      "const(value=0.0005,bounds=[0.0005,0.04])*wendland(ard,length_scale=[0.15,0.15,0.15],"
      "bounds=[0.05,0.4])+white(noise=0.0001,bounds=[0.0001,0.0005])";
  for (const char* regressor : {"sparse-vfe", "sparse-fitc", "compact"}) {
    const bool compact = std::string(regressor) == "compact";
    LearnerConfig config = testing::fixed_kernel_config(compact ? wendland : testing::kShortKernel);
    if (compact) config.nullspace_kernel = wendland;
    config.regressor = regressor;
    config.inducing = 16;
    IlosaLearner learner(config);
    learner.train(build_training_set({testing::arc_demonstration(60, 7)}, 2));
    Command command = learner.make_command();
    const Eigen::Vector4d q(1, 0, 0, 0);
    const Eigen::Vector3d x(0.55, 0.12, 0.31);
    for (int i = 0; i < 100; ++i) {  // sizes the workspaces (compact: for the most neighbours)
      learner.command(x + Eigen::Vector3d(0.001 * i, 0, 0), q, command);
    }
    const long before = malloc_calls.load();
    for (int i = 0; i < 100; ++i) {
      learner.command(x + Eigen::Vector3d(0.001 * i, 0, 0), q, command);
    }
    EXPECT_EQ(malloc_calls.load() - before, 0) << regressor;
  }
}

}  // namespace
}  // namespace ilosa::learners
