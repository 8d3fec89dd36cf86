// Task parameters: defaults, overrides, and errors that name the key and the value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "tasks/task_parameters.hpp"

namespace ilosa::tasks {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<ParameterSpec> specs() {
  return {{"release_force_n", 30.0, 1.0, 200.0, "force that releases the detent"},
          {"loops", 5.0, 1.0, 50.0, "number of loops", true}};
}

TEST(TaskParameters, DefaultsFillWhatIsNotGiven) {
  const TaskParameters p("unplug", specs(), {{"loops", 7.0}});
  EXPECT_EQ(p.get("release_force_n"), 30.0);
  EXPECT_EQ(p.get_int("loops"), 7);
  EXPECT_EQ(p.values().size(), 2u);
}

TEST(TaskParameters, AnUnknownKeyListsTheKnownOnes) {
  EXPECT_THAT(
      [] {
        TaskParameters("unplug", specs(), {{"release_force", 30.0}});
      },
      ThrowsMessage<InvalidInput>(AllOf(HasSubstr("task 'unplug'"),
                                        HasSubstr("unknown parameter 'release_force'"),
                                        HasSubstr("release_force_n, loops"))));
}

TEST(TaskParameters, AValueOutOfRangeNamesKeyRangeAndValue) {
  EXPECT_THAT(
      [] {
        TaskParameters("unplug", specs(), {{"release_force_n", 500.0}});
      },
      ThrowsMessage<InvalidInput>(
          HasSubstr("parameter release_force_n must be in [1, 200], got 500")));
  EXPECT_THAT(
      [] {
        TaskParameters("unplug", specs(), {{"release_force_n", std::nan("")}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("release_force_n")));
  EXPECT_THAT(
      [] {
        TaskParameters("unplug", specs(), {{"loops", 2.5}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("loops must be a whole number, got 2.5")));
}

}  // namespace
}  // namespace ilosa::tasks
