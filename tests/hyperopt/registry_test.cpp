#include "hyperopt/registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(OptimizerRegistry, ListsBothBackendsSorted) {
  EXPECT_THAT(optimizer_names(), ElementsAre("ceres-lbfgs", "nlopt-lbfgs"));
  for (const auto& name : optimizer_names()) EXPECT_EQ(make_optimizer(name)->name(), name);
}

TEST(OptimizerRegistry, UnknownNameIsAnErrorListingTheKnownNames) {
  try {
    make_optimizer("lbfgs");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown optimizer 'lbfgs'; known: ceres-lbfgs, nlopt-lbfgs"));
  }
}

TEST(OptimizerRegistry, InvalidOptionsAreRejectedAtConstruction) {
  OptimizerOptions options;
  options.lbfgs_memory = 0;
  EXPECT_THROW(make_optimizer("nlopt-lbfgs", options), InvalidInput);
  EXPECT_THROW(make_optimizer("ceres-lbfgs", options), InvalidInput);
}

}  // namespace
}  // namespace ilosa::hyperopt
