// TCP wrench sources: schedules, the seeded random pushes of the paper, the teacher's hand.
#include "control/external_forces.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/errors.hpp"

namespace ilosa::control {
namespace {

RobotState at_time(double t) {
  RobotState s;
  s.time_s = t;
  return s;
}

TEST(ScheduledWrench, ActsOnItsHalfOpenIntervalsAndAdds) {
  ScheduledWrench::Segment a{0.1, 0.3, (Vector6d() << 1, 0, 0, 0, 0, 0).finished()};
  ScheduledWrench::Segment b{0.2, 0.4, (Vector6d() << 0, 2, 0, 0, 0, 1).finished()};
  ScheduledWrench schedule({a, b});
  EXPECT_EQ(schedule.wrench(at_time(0.05)), Vector6d::Zero());
  EXPECT_EQ(schedule.wrench(at_time(0.1))[0], 1.0);
  EXPECT_EQ(schedule.wrench(at_time(0.25)), a.F_W + b.F_W);
  EXPECT_EQ(schedule.wrench(at_time(0.3))[0], 0.0);
  EXPECT_EQ(schedule.wrench(at_time(0.4)), Vector6d::Zero());
  EXPECT_THAT(
      [] {
        ScheduledWrench({{0.5, 0.5, Vector6d::Zero()}});
      },
      ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("segment 0")));
}

TEST(RandomForceDisturbance, IsReproducibleFromItsSeedAndHasThePapersStatistics) {
  RandomForceDisturbance::Options options;  // N(10, 5) N per axis every 0.2 s
  options.seed = 42;
  RandomForceDisturbance a(options), b(options);
  std::vector<double> magnitudes;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.2 * k + 0.05;
    const Vector6d Fa = a.wrench(at_time(t));
    EXPECT_EQ(Fa, b.wrench(at_time(t)));
    EXPECT_EQ(Fa.tail<3>(), Eigen::Vector3d::Zero());
    for (int i = 0; i < 3; ++i) magnitudes.push_back(std::abs(Fa[i]));
  }
  // |N(10, 5)|: mean ≈ 10.0 (the fold below zero is 2.3 % of the mass), std ≈ 5 (seed 42).
  double mean = 0.0;
  for (double m : magnitudes) mean += m;
  mean /= static_cast<double>(magnitudes.size());
  double var = 0.0;
  for (double m : magnitudes) var += (m - mean) * (m - mean);
  const double stddev = std::sqrt(var / static_cast<double>(magnitudes.size() - 1));
  std::printf("random pushes (seed 42): mean |F| %.3f N, std %.3f N over %zu draws\n", mean, stddev,
              magnitudes.size());
  EXPECT_NEAR(mean, 10.0, 0.3);
  EXPECT_NEAR(stddev, 5.0, 0.3);

  options.seed = 43;
  RandomForceDisturbance c(options);
  EXPECT_NE(c.wrench(at_time(0.05)),
            RandomForceDisturbance(RandomForceDisturbance::Options{}).wrench(at_time(0.05)));
}

TEST(RandomForceDisturbance, HoldsEachPushForItsHoldTimeAndThenStops) {
  RandomForceDisturbance::Options options;
  options.hold_s = 0.05;
  options.start_s = 1.0;
  options.end_s = 2.0;
  RandomForceDisturbance d(options);
  EXPECT_EQ(d.wrench(at_time(0.5)), Vector6d::Zero());
  const Vector6d F = d.wrench(at_time(1.01));
  EXPECT_GT(F.head<3>().norm(), 0.0);
  EXPECT_EQ(d.wrench(at_time(1.04)), F);
  EXPECT_EQ(d.wrench(at_time(1.06)), Vector6d::Zero());
  EXPECT_EQ(d.wrench(at_time(2.5)), Vector6d::Zero());
}

TEST(TeacherHand, IsASpringDamperToTheTargetWithABoundedForce) {
  TeacherHand::Options options;
  TeacherHand hand([](double t) { return Eigen::Vector3d(0.1 * t, 0, 0); }, options);
  RobotState s = at_time(1.0);
  s.V_WE[0] = 0.02;
  const Vector6d F = hand.wrench(s);
  EXPECT_NEAR(F[0], 300.0 * 0.1 - 30.0 * 0.02, 1e-12);
  s.p_WE_m = Eigen::Vector3d(-1, 0, 0);
  EXPECT_NEAR(hand.wrench(s).head<3>().norm(), options.max_force_n, 1e-9);
}

}  // namespace
}  // namespace ilosa::control
