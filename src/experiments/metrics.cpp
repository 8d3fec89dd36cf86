#include "experiments/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "common/math_constants.hpp"

namespace ilosa::experiments {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

MeanStd mean_and_std(const std::vector<double>& values) {
  MeanStd out;
  double sum = 0;
  for (double x : values)
    if (std::isfinite(x)) {
      sum += x;
      ++out.n;
    }
  if (out.n == 0) {
    out.mean = out.std = out.median = out.q1 = out.q3 = kNaN;
    return out;
  }
  out.mean = sum / static_cast<double>(out.n);
  double squares = 0;
  for (double x : values)
    if (std::isfinite(x)) squares += (x - out.mean) * (x - out.mean);
  out.std = out.n > 1 ? std::sqrt(squares / static_cast<double>(out.n - 1)) : 0.0;
  std::vector<double> sorted;
  for (double x : values)
    if (std::isfinite(x)) sorted.push_back(x);
  std::sort(sorted.begin(), sorted.end());
  const auto quantile = [&](double q) {
    const double s = q * static_cast<double>(sorted.size() - 1);
    const auto i = static_cast<std::size_t>(s);
    const double w = s - static_cast<double>(i);
    return i + 1 < sorted.size() ? (1 - w) * sorted[i] + w * sorted[i + 1] : sorted[i];
  };
  out.median = quantile(0.5);
  out.q1 = quantile(0.25);
  out.q3 = quantile(0.75);
  return out;
}

SpeedSummary::SpeedSummary(double window_s, double moving_mps)
    : window_s_(window_s), moving_mps_(moving_mps) {
  require(window_s > 0 && moving_mps >= 0,
          "speed summary: window must be > 0 and threshold >= 0, got ", window_s, " and ",
          moving_mps);
}

void SpeedSummary::add(const Eigen::Ref<const Eigen::VectorXd>& t,
                       const Eigen::Ref<const Eigen::MatrixXd>& positions) {
  require(t.size() == positions.rows(), "speed summary: ", t.size(), " times but ",
          positions.rows(), " position rows");
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    // The first sample at least one window later (a round-off below a sample period counts).
    j = std::max(j, i + 1);
    while (j < t.size() && t(j) - t(i) < window_s_ - 1e-9) ++j;
    if (j >= t.size()) break;
    const double speed = (positions.row(j) - positions.row(i)).norm() / (t(j) - t(i));
    peak_ = std::max(peak_, speed);
    if (speed > moving_mps_) {
      moving_sum_ += speed;
      ++moving_windows_;
    }
  }
}

double SpeedSummary::peak_mps() const { return peak_ >= 0 ? peak_ : kNaN; }

double SpeedSummary::mean_mps() const {
  return moving_windows_ > 0 ? moving_sum_ / static_cast<double>(moving_windows_) : kNaN;
}

double rmse(const Eigen::Ref<const Eigen::MatrixXd>& a,
            const Eigen::Ref<const Eigen::MatrixXd>& b) {
  require(a.rows() == b.rows() && a.cols() == b.cols() && a.rows() > 0,
          "rmse: arrays must have the same non-zero shape, got ", a.rows(), "x", a.cols(), " and ",
          b.rows(), "x", b.cols());
  return std::sqrt((a - b).rowwise().squaredNorm().mean());
}

Eigen::MatrixXd resample(const Eigen::Ref<const Eigen::MatrixXd>& path, int samples) {
  require(path.rows() >= 2 && samples >= 2, "resample: need >= 2 rows and samples, got ",
          path.rows(), " rows and ", samples, " samples");
  Eigen::MatrixXd out(samples, path.cols());
  const double last = static_cast<double>(path.rows() - 1);
  for (int k = 0; k < samples; ++k) {
    const double s = last * k / (samples - 1);
    const auto i = std::min(static_cast<Eigen::Index>(s), path.rows() - 2);
    const double w = s - static_cast<double>(i);
    out.row(k) = (1 - w) * path.row(i) + w * path.row(i + 1);
  }
  return out;
}

double consistency_m(const std::vector<Eigen::MatrixXd>& loops, int samples) {
  std::vector<Eigen::MatrixXd> r;
  for (const auto& loop : loops) r.push_back(resample(loop, samples));
  double worst = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = i + 1; j < r.size(); ++j) worst = std::max(worst, rmse(r[i], r[j]));
  return worst;
}

std::vector<Eigen::Index> loop_boundaries(const Eigen::Ref<const Eigen::MatrixXd>& positions, int u,
                                          int v) {
  require(u >= 0 && v >= 0 && u < positions.cols() && v < positions.cols() && u != v,
          "loop_boundaries: bad plane columns ", u, ", ", v);
  std::vector<Eigen::Index> bounds;
  if (positions.rows() < 3) return bounds;
  const Eigen::RowVectorXd c = positions.colwise().mean();
  auto angle = [&](Eigen::Index i) {
    return std::atan2(positions(i, v) - c(v), positions(i, u) - c(u));
  };
  double unwrapped = angle(0);
  double previous = unwrapped;
  double loop_start_angle = unwrapped;
  Eigen::Index loop_start = 0;
  for (Eigen::Index i = 1; i < positions.rows(); ++i) {
    const double a = angle(i);
    double d = a - previous;
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    unwrapped += d;
    previous = a;
    if (std::abs(unwrapped - loop_start_angle) >= 2 * kPi - 1e-9) {  // round-off of the sum
      if (bounds.empty()) bounds.push_back(loop_start);
      bounds.push_back(i);
      loop_start = i;
      loop_start_angle = unwrapped;
    }
  }
  return bounds;
}

std::vector<Eigen::MatrixXd> split_loops(const Eigen::Ref<const Eigen::MatrixXd>& positions, int u,
                                         int v) {
  const auto b = loop_boundaries(positions, u, v);
  std::vector<Eigen::MatrixXd> loops;
  for (std::size_t k = 0; k + 1 < b.size(); ++k)
    loops.emplace_back(positions.middleRows(b[k], b[k + 1] - b[k] + 1));
  return loops;
}

double peak_speed(const Eigen::Ref<const Eigen::VectorXd>& t,
                  const Eigen::Ref<const Eigen::MatrixXd>& velocities, double from_s, double to_s) {
  require(t.size() == velocities.rows(), "peak_speed: ", t.size(), " times but ", velocities.rows(),
          " velocity rows");
  double peak = kNaN;
  for (Eigen::Index i = 0; i < t.size(); ++i)
    if (t(i) >= from_s && t(i) <= to_s) {
      const double s = velocities.row(i).norm();
      peak = std::isnan(peak) ? s : std::max(peak, s);
    }
  return peak;
}

double contact_loss_time(const Eigen::Ref<const Eigen::VectorXd>& t,
                         const Eigen::Ref<const Eigen::MatrixXd>& forces, double threshold_n,
                         double after_s) {
  require(t.size() == forces.rows(), "contact_loss_time: ", t.size(), " times but ", forces.rows(),
          " force rows");
  bool in_contact = false;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const bool touching = forces.row(i).norm() >= threshold_n;
    if (touching) {
      in_contact = true;
    } else if (t(i) <= after_s) {
      in_contact = false;  // a loss before after_s is not the one asked for
    } else if (in_contact) {
      return t(i);
    }
  }
  return kNaN;
}

}  // namespace ilosa::experiments
