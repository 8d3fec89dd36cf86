// The benchmark's metrics on hand-computed cases (docs/lasa.md gives the definitions).
#include <cmath>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "lasa/metrics.hpp"

namespace {

using ilosa::lasa::dtw_distance;
using ilosa::lasa::end_error;
using ilosa::lasa::resample_uniform;
using ilosa::lasa::swept_error_area;
using ilosa::lasa::velocity_rms_error;

// Points (0, 0), (1, 0), …, (n − 1, 0).
Eigen::MatrixXd straight_line(int n) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, 2);
  for (int i = 0; i < n; ++i) c(i, 0) = i;
  return c;
}

Eigen::MatrixXd sine_curve(int n, double shift) {
  Eigen::MatrixXd c(n, 2);
  for (int i = 0; i < n; ++i) {
    const double s = std::max(0.0, i - shift) / (n - 1);
    c.row(i) << 30 * s, 10 * std::sin(6 * s);
  }
  return c;
}

TEST(LasaMetrics, IdenticalCurvesGiveZero) {
  const Eigen::MatrixXd c = sine_curve(200, 0);
  EXPECT_EQ(dtw_distance(c, c), 0.0);
  // Resampling a curve onto its own sample count reproduces it up to round-off.
  EXPECT_NEAR(swept_error_area(c, c), 0.0, 1e-12);
  EXPECT_EQ(velocity_rms_error(c, c), 0.0);
  EXPECT_EQ(end_error(c, c.row(199).transpose()), 0.0);
}

TEST(LasaMetrics, KnownOffsetGivesTheKnownAreaAndDistance) {
  // A straight line and the same line 2 units away: every point's nearest partner is its own
  // twin at distance 2 (any other pairing is longer), so DTW is 2; the swept area is the
  // 9 × 2 rectangle between them.
  const Eigen::MatrixXd a = straight_line(10);
  Eigen::MatrixXd b = a;
  b.col(1).array() += 2;
  EXPECT_DOUBLE_EQ(dtw_distance(a, b), 2.0);
  EXPECT_DOUBLE_EQ(dtw_distance(b, a), 2.0);
  EXPECT_NEAR(swept_error_area(b, a), 18.0, 1e-12);
  // Velocities off by (3, 4) everywhere: RMS 5. A curve ending at (3, 4): 5 from the origin.
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(10, 2), w = v;
  w.col(0).array() += 3;
  w.col(1).array() += 4;
  EXPECT_DOUBLE_EQ(velocity_rms_error(w, v), 5.0);
  EXPECT_DOUBLE_EQ(end_error(w, Eigen::Vector2d::Zero()), 5.0);
}

TEST(LasaMetrics, SweptAreaOfATriangle) {
  // Demonstration (0,0)→(1,0), reproduction (0,0)→(1,1): the area between them is the
  // triangle (0,0), (1,0), (1,1) of area 1/2.
  Eigen::MatrixXd demo(2, 2), rep(2, 2);
  demo << 0, 0, 1, 0;
  rep << 0, 0, 1, 1;
  EXPECT_DOUBLE_EQ(swept_error_area(rep, demo), 0.5);
  // The reproduction is resampled to the demonstration's count: a 3-point version of the same
  // straight reproduction sweeps the same area against a 5-point demonstration.
  Eigen::MatrixXd demo5(5, 2), rep3(3, 2);
  demo5 << 0, 0, 0.25, 0, 0.5, 0, 0.75, 0, 1, 0;
  rep3 << 0, 0, 0.5, 0.5, 1, 1;
  EXPECT_NEAR(swept_error_area(rep3, demo5), 0.5, 1e-15);
}

TEST(LasaMetrics, DtwIgnoresATimeShift) {
  // The same curve, the second held at its start for 15 samples: DTW aligns them exactly while
  // the sample-by-sample distance does not.
  const Eigen::MatrixXd a = sine_curve(300, 0);
  const Eigen::MatrixXd b = sine_curve(300, 15);
  EXPECT_EQ(dtw_distance(a.topRows(285), b), 0.0);
  EXPECT_GT((a - b).rowwise().norm().mean(), 0.1);
  // Holding the start and dropping the end: DTW is the mean of the dropped tail's distances to
  // the last shared point over the path, positive but far below the lockstep distance.
  EXPECT_GT(dtw_distance(a, b), 0.0);
  EXPECT_LT(dtw_distance(a, b), 0.2 * (a - b).rowwise().norm().mean());
}

TEST(LasaMetrics, DtwPathLengthAveragesTheCost) {
  // a = (0,0),(1,0),(2,0); b = (0,1),(2,1): best path (0,0),(1,0),(2,1) or (0,0),(1,1),(2,1)
  // costs 1 + √2 + 1 over 3 pairs (the diagonal is preferred on a tie).
  Eigen::MatrixXd a = straight_line(3), b(2, 2);
  b << 0, 1, 2, 1;
  EXPECT_DOUBLE_EQ(dtw_distance(a, b), (2 + std::sqrt(2.0)) / 3);
}

TEST(LasaMetrics, ResampleIsLinearInTheSampleIndex) {
  const Eigen::MatrixXd c = straight_line(3);  // x = 0, 1, 2
  const Eigen::MatrixXd r = resample_uniform(c, 5);
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(r(k, 0), 0.5 * k);
  const Eigen::MatrixXd one = resample_uniform(c.topRows(1), 4);
  EXPECT_EQ(one.rows(), 4);
  EXPECT_EQ(one.col(0).cwiseAbs().maxCoeff(), 0.0);
}

TEST(LasaMetrics, BadCurvesAreInvalidInput) {
  EXPECT_THROW(dtw_distance(Eigen::MatrixXd(0, 2), straight_line(3)), ilosa::InvalidInput);
  EXPECT_THROW(velocity_rms_error(straight_line(3), straight_line(4)), ilosa::InvalidInput);
  Eigen::MatrixXd nan = straight_line(3);
  nan(1, 1) = std::nan("");
  EXPECT_THROW(swept_error_area(nan, straight_line(3)), ilosa::InvalidInput);
}

}  // namespace
