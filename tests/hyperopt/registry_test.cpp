#include "hyperopt/registry.hpp"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

TEST(OptimizerRegistry, ListsTheBackendsSorted) {
  const auto names = optimizer_names();
  EXPECT_FALSE(names.empty());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const auto& name : optimizer_names()) EXPECT_EQ(make_optimizer(name)->name(), name);
}

TEST(OptimizerRegistry, UnknownNameIsAnErrorListingTheKnownNames) {
  try {
    make_optimizer("lbfgs");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("unknown optimizer 'lbfgs'; known: " + join_names(optimizer_names())));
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
