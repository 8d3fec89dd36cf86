#pragma once
// The paper's metrics on recorded time series (Franzese et al. 2021, Sec. V), as plain functions
// of arrays so that every one is checked on hand-computed cases.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace ilosa::experiments {

struct MeanStd {
  double mean = 0;
  double std = 0;  ///< sample standard deviation (n − 1); 0 for a single value
  std::size_t n = 0;
  /// Robust companions, for metrics a few runaways dominate: median and the quartiles (linear
  /// interpolation between order statistics); NaN without values.
  double median = 0;
  double q1 = 0;
  double q3 = 0;
};
/// Mean, sample standard deviation, median and quartiles; NaNs are skipped (n counts the
/// finite values).
MeanStd mean_and_std(const std::vector<double>& values);

/// The speed of a recorded motion, estimated alike for a 10 Hz demonstration and a 100 Hz
/// roll-out: |p(t + w) − p(t)| / w over a window w (0.1 s: one sample of a demonstration).
/// Peak: the largest windowed speed; mean: over the windows in which the TCP moved faster than
/// `moving_mps` (standing at the goal is not part of how fast a motion was executed).
class SpeedSummary {
 public:
  explicit SpeedSummary(double window_s = 0.1, double moving_mps = 0.01);
  /// Adds one motion: times (increasing) and T × 3 positions.
  void add(const Eigen::Ref<const Eigen::VectorXd>& t,
           const Eigen::Ref<const Eigen::MatrixXd>& positions);
  double peak_mps() const;  ///< NaN before any window
  double mean_mps() const;  ///< NaN without a moving window

 private:
  double window_s_;
  double moving_mps_;
  double peak_ = -1;
  double moving_sum_ = 0;
  long moving_windows_ = 0;
};

/// Root mean square of the row-wise Euclidean distances of two T × D arrays.
double rmse(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b);

/// A trajectory (T × D, T >= 2) resampled to `samples` points, linearly, uniform in sample index
/// (a loop's phase when the policy rate is constant).
Eigen::MatrixXd resample(const Eigen::Ref<const Eigen::MatrixXd>& path, int samples);

/// Consistency of a periodic motion: the largest RMSE between any two loops, each resampled to
/// `samples` points (the paper's "max RMSE between loops"). 0 for fewer than two loops.
double consistency_m(const std::vector<Eigen::MatrixXd>& loops, int samples = 200);

/// Splits a periodic planar motion into loops: the angle of (p − c) in the plane of the two
/// columns `u` and `v` (c: the mean of the positions) is unwrapped, and a loop ends each time it
/// has advanced 2π since the loop began (either turning direction). Returns the row index where
/// each complete loop starts, plus the row where the last complete one ends (loops + 1 entries;
/// empty without a complete loop).
std::vector<Eigen::Index> loop_boundaries(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                          int u = 0, int v = 1);

/// The loops of loop_boundaries as separate arrays (rows [b_i, b_{i+1}]).
std::vector<Eigen::MatrixXd> split_loops(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                         int u = 0, int v = 1);

/// Largest |v| over samples with t in [from_s, to_s]; `velocities` is T × D. NaN if none.
double peak_speed(const Eigen::Ref<const Eigen::VectorXd>& t,
                  const Eigen::Ref<const Eigen::MatrixXd>& velocities, double from_s, double to_s);

/// The first time after `after_s` at which |force| falls below `threshold_n` having been at or
/// above it since an earlier sample (a contact that is lost); NaN if it never happens.
double contact_loss_time(const Eigen::Ref<const Eigen::VectorXd>& t,
                         const Eigen::Ref<const Eigen::MatrixXd>& forces, double threshold_n,
                         double after_s = -1e300);

}  // namespace ilosa::experiments
