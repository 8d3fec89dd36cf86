#include "hyperopt/optimizer_options.hpp"

#include <functional>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

TEST(OptimizerOptions, DefaultsAreValid) { EXPECT_NO_THROW(OptimizerOptions().validate()); }

TEST(OptimizerOptions, EachInvalidFieldIsNamedWithItsValue) {
  struct Case {
    std::function<void(OptimizerOptions&)> change;
    std::string expected;
  };
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {[](auto& o) { o.max_evaluations = 0; }, "max_evaluations must be >= 1, got 0"},
      {[](auto& o) { o.relative_function_tolerance = -1e-3; },
       "relative_function_tolerance must be finite and >= 0, got -0.001"},
      {[&](auto& o) { o.relative_parameter_tolerance = nan; },
       "relative_parameter_tolerance must be finite and >= 0, got nan"},
      {[&](auto& o) { o.gradient_tolerance = inf; },
       "gradient_tolerance must be finite and >= 0, got inf"},
      {[](auto& o) { o.lbfgs_memory = 0; }, "lbfgs_memory must be in [1, 1000], got 0"},
      {[](auto& o) { o.lbfgs_memory = 1001; }, "lbfgs_memory must be in [1, 1000], got 1001"},
      {[](auto& o) { o.max_seconds = 0; }, "max_seconds must be > 0, got 0"},
      {[&](auto& o) { o.max_seconds = nan; }, "max_seconds must be > 0, got nan"},
  };
  for (const auto& c : cases) {
    OptimizerOptions o;
    c.change(o);
    try {
      o.validate();
      ADD_FAILURE() << "no error for " << c.expected;
    } catch (const InvalidInput& e) {
      EXPECT_THAT(e.what(), HasSubstr("OptimizerOptions." + c.expected));
    }
  }
}

TEST(OptimizerOptions, ZeroTolerancesDisableTestsAndAreValid) {
  OptimizerOptions o;
  o.relative_function_tolerance = 0;
  o.relative_parameter_tolerance = 0;
  o.gradient_tolerance = 0;
  EXPECT_NO_THROW(o.validate());
}

}  // namespace
}  // namespace ilosa::hyperopt
