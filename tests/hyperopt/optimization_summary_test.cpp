#include "hyperopt/optimization_summary.hpp"

#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

OptimizationSummary finished(Status status, double value) {
  OptimizationSummary s;
  s.optimizer = "nlopt-lbfgs";
  s.x = Eigen::VectorXd::Zero(2);
  s.value = value;
  s.status = status;
  return s;
}

TEST(OptimizationSummary, UsableNeedsAUsableStatusAndAFiniteValue) {
  EXPECT_TRUE(finished(Status::converged_function_tolerance, 1.5).usable());
  EXPECT_TRUE(finished(Status::roundoff_limited, -3).usable());
  EXPECT_FALSE(finished(Status::failure, 1.5).usable());
  EXPECT_FALSE(finished(Status::converged, std::numeric_limits<double>::infinity()).usable());
  auto empty = finished(Status::converged, 1);
  empty.x.resize(0);
  EXPECT_FALSE(empty.usable());
  EXPECT_FALSE(OptimizationSummary().usable());
}

TEST(OptimizationSummary, BriefReportNamesOptimizerStatusAndCounts) {
  auto s = finished(Status::max_evaluations, 0.25);
  s.evaluations = 7;
  s.message = "NLopt: MAXEVAL_REACHED";
  const std::string report = s.brief_report();
  EXPECT_THAT(report, HasSubstr("nlopt-lbfgs: max_evaluations"));
  EXPECT_THAT(report, HasSubstr("7 evaluations"));
  EXPECT_THAT(report, HasSubstr("MAXEVAL_REACHED"));
}

}  // namespace
}  // namespace ilosa::hyperopt
