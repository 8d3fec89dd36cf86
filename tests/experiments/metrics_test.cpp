// The metrics on hand-computed cases.
#include <cmath>

#include <gtest/gtest.h>

#include "experiments/metrics.hpp"

namespace ilosa::experiments {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ExperimentsMetrics, MeanAndSampleStd) {
  const auto m = mean_and_std({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.std, std::sqrt(5.0 / 3.0));  // (2.25 + 0.25 + 0.25 + 2.25) / 3
  EXPECT_EQ(m.n, 4u);
  EXPECT_DOUBLE_EQ(mean_and_std({7}).std, 0);
  EXPECT_EQ(mean_and_std({1, NAN, 3}).n, 2u);
  EXPECT_TRUE(std::isnan(mean_and_std({}).mean));
}

TEST(ExperimentsMetrics, RmseOfAConstantOffsetIsTheOffset) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(10, 3);
  Eigen::MatrixXd b = a;
  b.col(0).array() += 0.03;
  b.col(1).array() -= 0.04;
  EXPECT_NEAR(rmse(a, b), 0.05, 1e-15);
  // Distances 0 and 2: sqrt((0 + 4) / 2).
  Eigen::MatrixXd c(2, 1), d(2, 1);
  c << 0, 0;
  d << 0, 2;
  EXPECT_NEAR(rmse(c, d), std::sqrt(2.0), 1e-15);
}

TEST(ExperimentsMetrics, ResampleIsLinearInSampleIndex) {
  Eigen::MatrixXd p(3, 1);
  p << 0, 1, 3;
  const Eigen::MatrixXd r = resample(p, 5);
  EXPECT_DOUBLE_EQ(r(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(r(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(r(3, 0), 2.0);
  EXPECT_DOUBLE_EQ(r(4, 0), 3.0);
}

// `loops` turns of a circle of radius r, `per_loop` samples each, loop k shifted by k·shift in z.
Eigen::MatrixXd circle(int loops, int per_loop, double r, double shift) {
  Eigen::MatrixXd p(loops * per_loop + 1, 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double phase = 2 * kPi * static_cast<double>(i) / per_loop;
    const double loop = std::min<double>(static_cast<double>(i / per_loop), loops - 1);
    p.row(i) << r * std::cos(phase), r * std::sin(phase), loop * shift;
  }
  return p;
}

TEST(ExperimentsMetrics, LoopsOfACircleAreFoundAndTheirConsistencyIsTheLargestShift) {
  const Eigen::MatrixXd p = circle(5, 100, 0.1, 0.002);
  const auto loops = split_loops(p, 0, 1);
  ASSERT_EQ(loops.size(), 5u);
  // Loops 0 and 4 differ by 4 · 2 mm in z everywhere except the shared endpoint rows; the
  // resampled RMSE is at most 8 mm and close to it.
  const double c = consistency_m(loops, 200);
  EXPECT_LE(c, 0.008 + 1e-12);
  EXPECT_GE(c, 0.0079);
  // Turning the other way counts too; half a loop more is not a loop.
  Eigen::MatrixXd reversed = circle(3, 50, 0.2, 0).colwise().reverse();
  EXPECT_EQ(split_loops(reversed, 0, 1).size(), 3u);
  EXPECT_EQ(split_loops(circle(1, 100, 0.1, 0).topRows(60), 0, 1).size(), 0u);
  EXPECT_DOUBLE_EQ(consistency_m({}), 0);
}

TEST(ExperimentsMetrics, IdenticalLoopsAreConsistentToRoundOff) {
  const auto loops = split_loops(circle(4, 80, 0.1, 0), 0, 1);
  ASSERT_EQ(loops.size(), 4u);
  EXPECT_LE(consistency_m(loops), 1e-12);
}

TEST(ExperimentsMetrics, PeakSpeedInAWindow) {
  Eigen::VectorXd t(5);
  t << 0, 1, 2, 3, 4;
  Eigen::MatrixXd v(5, 2);
  v << 9, 0, 0, 1, 3, 4, 0, 2, 0, 0;
  EXPECT_DOUBLE_EQ(peak_speed(t, v, 1, 4), 5);  // |(3, 4)|
  EXPECT_DOUBLE_EQ(peak_speed(t, v, 2.5, 4), 2);
  EXPECT_DOUBLE_EQ(peak_speed(t, v, 0, 0), 9);
  EXPECT_TRUE(std::isnan(peak_speed(t, v, 5, 6)));
}

TEST(ExperimentsMetrics, ContactLossIsTheFirstDropAfterContact) {
  Eigen::VectorXd t(7);
  t << 0, 1, 2, 3, 4, 5, 6;
  Eigen::MatrixXd f(7, 1);
  f << 0, 5, 6, 0, 7, 8, 0.5;
  EXPECT_DOUBLE_EQ(contact_loss_time(t, f, 2), 3);
  EXPECT_DOUBLE_EQ(contact_loss_time(t, f, 2, 3), 6);  // the loss at 3 is not after 3
  EXPECT_TRUE(std::isnan(contact_loss_time(t, f, 10)));
}

}  // namespace
}  // namespace ilosa::experiments
