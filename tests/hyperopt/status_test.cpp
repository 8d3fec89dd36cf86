#include "hyperopt/status.hpp"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

TEST(Status, EveryStatusRoundTripsThroughADistinctName) {
  std::set<std::string> names;
  for (const Status s : all_statuses()) {
    const std::string name = to_string(s);
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    EXPECT_EQ(status_from_string(name), s) << name;
  }
  EXPECT_EQ(names.size(), 12u);
  EXPECT_EQ(to_string(Status::roundoff_limited), "roundoff_limited");
}

TEST(Status, UnknownNameIsAnErrorListingTheKnownNames) {
  try {
    status_from_string("Converged");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("'Converged'"));
    EXPECT_THAT(e.what(), HasSubstr("converged_function_tolerance, "));
    EXPECT_THAT(e.what(), HasSubstr("invalid_input"));
  }
}

TEST(Status, ConvergedKindsBudgetsAndProgressStopsAreUsableFailuresAreNot) {
  for (const Status s :
       {Status::converged_function_tolerance, Status::converged_parameter_tolerance,
        Status::converged_gradient_tolerance, Status::converged}) {
    EXPECT_TRUE(is_converged(s)) << to_string(s);
    EXPECT_TRUE(is_usable(s)) << to_string(s);
  }
  for (const Status s : {Status::max_evaluations, Status::max_time, Status::roundoff_limited,
                         Status::line_search_failed}) {
    EXPECT_FALSE(is_converged(s)) << to_string(s);
    EXPECT_TRUE(is_usable(s)) << to_string(s);
  }
  for (const Status s :
       {Status::infeasible_start, Status::forced_stop, Status::failure, Status::invalid_input}) {
    EXPECT_FALSE(is_converged(s)) << to_string(s);
    EXPECT_FALSE(is_usable(s)) << to_string(s);
  }
}

}  // namespace
}  // namespace ilosa::hyperopt
