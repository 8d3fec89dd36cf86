#include "hyperopt/bounds.hpp"

#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

std::string validation_error(const Bounds& b) {
  try {
    b.validate();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(Bounds, AcceptsAFiniteNonEmptyBox) {
  const Bounds b{vec({-1, 0}), vec({1, 2})};
  EXPECT_NO_THROW(b.validate());
  EXPECT_EQ(b.dimension(), 2);
}

TEST(Bounds, ErrorsNameTheEntryAndItsValues) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(validation_error({Eigen::VectorXd(), Eigen::VectorXd()}), HasSubstr("empty"));
  EXPECT_THAT(validation_error({vec({0, 0}), vec({1})}),
              HasSubstr("lower has 2 entries but upper has 1"));
  EXPECT_THAT(validation_error({vec({0, -inf}), vec({1, 1})}),
              HasSubstr("bounds.lower[1] must be finite, got -inf"));
  EXPECT_THAT(validation_error({vec({0, 0}), vec({1, std::nan("")})}),
              HasSubstr("bounds.upper[1] must be finite, got nan"));
  EXPECT_THAT(validation_error({vec({0, 2.5}), vec({1, 2.5})}),
              HasSubstr("bounds.lower[1] = 2.5 must be < bounds.upper[1] = 2.5"));
}

TEST(Bounds, RequireInsideNamesTheArgumentTheEntryAndTheValue) {
  const Bounds b{vec({-1, 0}), vec({1, 2})};
  EXPECT_NO_THROW(b.require_inside(vec({-1, 2}), "x0"));  // bounds are closed
  try {
    b.require_inside(vec({0, 2.25}), "x0");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("x0[1] = 2.25 is outside the bounds [0, 2]"));
  }
  EXPECT_THROW(b.require_inside(vec({0}), "x0"), InvalidInput);
  EXPECT_THROW(b.require_inside(vec({0, std::nan("")}), "x0"), InvalidInput);
}

TEST(Bounds, ContainsAndClamp) {
  const Bounds b{vec({-1, 0}), vec({1, 2})};
  EXPECT_TRUE(b.contains(vec({1, 0})));
  EXPECT_FALSE(b.contains(vec({1.5, 0})));
  EXPECT_FALSE(b.contains(vec({0})));
  EXPECT_EQ(b.clamp(vec({-3, 5})), vec({-1, 2}));
}

TEST(Bounds, ProjectedGradientIgnoresComponentsPushingAgainstAnActiveBound) {
  const Bounds b{vec({-1, 0}), vec({1, 2})};
  // Inside the box it is the gradient's max-norm.
  EXPECT_DOUBLE_EQ(b.projected_gradient_norm(vec({0, 1}), vec({0.5, -0.25})), 0.5);
  // At x0 = 1 (upper) a negative gradient asks to go further up: not a violation.
  EXPECT_DOUBLE_EQ(b.projected_gradient_norm(vec({1, 1}), vec({-3, 0.25})), 0.25);
  // A positive one points back inside: it counts.
  EXPECT_DOUBLE_EQ(b.projected_gradient_norm(vec({1, 1}), vec({0.75, 0})), 0.75);
  // Near a bound the projected step is cut at the bound.
  EXPECT_DOUBLE_EQ(b.projected_gradient_norm(vec({0, 0.125}), vec({0, 4})), 0.125);
}

}  // namespace
}  // namespace ilosa::hyperopt
