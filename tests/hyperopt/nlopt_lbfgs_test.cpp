#include "hyperopt/nlopt_lbfgs.hpp"

#include <map>

#include <nlopt.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

TEST(NloptLbfgs, EveryNloptResultCodeMapsToAStatus) {
  const std::map<int, Status> expected = {
      {NLOPT_FAILURE, Status::line_search_failed},
      {NLOPT_INVALID_ARGS, Status::invalid_input},
      {NLOPT_OUT_OF_MEMORY, Status::failure},
      {NLOPT_ROUNDOFF_LIMITED, Status::roundoff_limited},
      {NLOPT_FORCED_STOP, Status::forced_stop},
      {NLOPT_SUCCESS, Status::converged},
      {NLOPT_STOPVAL_REACHED, Status::converged},
      {NLOPT_FTOL_REACHED, Status::converged_function_tolerance},
      {NLOPT_XTOL_REACHED, Status::converged_parameter_tolerance},
      {NLOPT_MAXEVAL_REACHED, Status::max_evaluations},
      {NLOPT_MAXTIME_REACHED, Status::max_time},
  };
  // Walk the whole range nlopt.h declares, so a code added by a newer NLopt fails this test
  // until it is mapped on purpose.
  for (int code = NLOPT_NUM_FAILURES + 1; code < NLOPT_NUM_RESULTS; ++code) {
    if (code == 0) continue;  // not a result code
    ASSERT_EQ(expected.count(code), 1u) << "unmapped NLopt code " << code;
    EXPECT_EQ(status_from_nlopt_result(code), expected.at(code))
        << nlopt_result_to_string(static_cast<nlopt_result>(code));
  }
  EXPECT_EQ(expected.size(), static_cast<size_t>(NLOPT_NUM_RESULTS - NLOPT_NUM_FAILURES - 2));
  EXPECT_EQ(status_from_nlopt_result(0), Status::failure);
  EXPECT_EQ(status_from_nlopt_result(42), Status::failure);
  EXPECT_EQ(status_from_nlopt_result(-42), Status::failure);
}

TEST(NloptLbfgs, ReportsNloptsOwnWordsAndNoIterationCount) {
  testing::Rosenbrock f(2);
  const auto s =
      make_nlopt_lbfgs()->minimize(f, testing::cube(2, -5, 5), Eigen::Vector2d(-1.2, 1.0));
  EXPECT_THAT(s.message, HasSubstr("NLopt: "));
  EXPECT_EQ(s.optimizer, "nlopt-lbfgs");
  EXPECT_EQ(s.iterations, -1);
  EXPECT_EQ(s.evaluations, f.calls) << "the start evaluation is shared with NLopt's first call";
}

TEST(NloptLbfgs, ReachesAnOptimumOnTheBoundExactly) {
  // NLopt handles the box natively, so the active coordinates end exactly on their bounds.
  testing::Quadratic f(Eigen::Vector3d(2.0, -0.5, -3.0));
  const auto s = make_nlopt_lbfgs()->minimize(f, testing::cube(3, -1, 1), Eigen::Vector3d::Zero());
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_EQ(s.x[0], 1.0);
  EXPECT_EQ(s.x[2], -1.0);
  EXPECT_NEAR(s.x[1], -0.5, 1e-8);
}

}  // namespace
}  // namespace ilosa::hyperopt
