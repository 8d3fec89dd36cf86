// TaskIntent's path helpers and validation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "tasks/task.hpp"

namespace ilosa::tasks {
namespace {

TaskIntent square_loop(int loops) {
  TaskIntent intent;
  const Eigen::Vector3d corners[4] = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}};
  double t = 0.0;
  for (int loop = 0; loop < loops; ++loop) {
    for (int c = 0; c < 4; ++c) {
      if (c == 0) {  // a loop starts where the last one ended
        if (loop == 0) intent.path.push_back({0.0, corners[0]});
        continue;
      }
      t += 1.0;
      intent.path.push_back({t, corners[c]});
    }
    t += 1.0;
    intent.path.push_back({t, corners[0]});
  }
  intent.loops = loops;
  intent.goal_W_m = corners[0];
  return intent;
}

TEST(TaskIntent, PositionIsLinearBetweenWaypointsAndClampedAtTheEnds) {
  const TaskIntent intent = square_loop(1);
  EXPECT_DOUBLE_EQ(intent.duration_s(), 4.0);
  EXPECT_TRUE(intent.position_at(0.5).isApprox(Eigen::Vector3d(0.05, 0, 0)));
  EXPECT_TRUE(intent.position_at(-1.0).isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(intent.position_at(9.0).isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(intent.position_at(2.5).isApprox(Eigen::Vector3d(0.05, 0.1, 0)));
}

TEST(TaskIntent, ClosestPointGivesDistanceTangentAndPathTime) {
  const TaskIntent intent = square_loop(1);
  const PathPoint c = intent.closest_point(Eigen::Vector3d(0.13, 0.04, 0.0));
  EXPECT_NEAR(c.distance_m, 0.03, 1e-12);
  EXPECT_NEAR(c.time_s, 1.4, 1e-12);
  EXPECT_TRUE(c.tangent_W.isApprox(Eigen::Vector3d::UnitY()));
}

TEST(TaskIntent, ClosestPointWithinATimeWindowPicksTheLoopInProgress) {
  const TaskIntent intent = square_loop(3);  // three loops over the same square
  const Eigen::Vector3d p(0.05, -0.01, 0.0);
  EXPECT_NEAR(intent.closest_point(p).time_s, 0.5, 1e-12);
  EXPECT_NEAR(intent.closest_point(p, 7.0, 10.0).time_s, 8.5, 1e-12);
}

TEST(TaskIntent, ForceRegionContainsItsBall) {
  TaskIntent intent = square_loop(1);
  intent.force_regions.push_back({Eigen::Vector3d(0.1, 0, 0), 0.02, Eigen::Vector3d::UnitZ(), 30});
  EXPECT_NE(intent.force_region_at(Eigen::Vector3d(0.11, 0.0, 0.01)), nullptr);
  EXPECT_EQ(intent.force_region_at(Eigen::Vector3d(0.13, 0.0, 0.0)), nullptr);
}

TEST(TaskIntent, ValidationNamesTheBrokenField) {
  TaskIntent intent = square_loop(1);
  EXPECT_NO_THROW(intent.validate("t"));
  intent.path[2].time_s = 0.5;
  EXPECT_THAT([&] { intent.validate("t"); },
              ::testing::ThrowsMessage<InvalidInput>(
                  ::testing::HasSubstr("task 't' intent: waypoint 2 time must increase")));
  intent = square_loop(1);
  intent.goal_tolerance_m = 0.0;
  EXPECT_THAT([&] { intent.validate("t"); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("goal_tolerance_m")));
}

}  // namespace
}  // namespace ilosa::tasks
