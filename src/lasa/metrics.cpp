#include "lasa/metrics.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "common/errors.hpp"

namespace ilosa::lasa {
namespace {

void require_curve(const Eigen::Ref<const Eigen::MatrixXd>& c, const char* name) {
  require(c.rows() >= 1 && c.cols() == 2, "lasa metrics: ", name,
          " must be a T × 2 curve with T >= 1, got ", c.rows(), " × ", c.cols());
  require(c.allFinite(), "lasa metrics: ", name, " has a non-finite value");
}

double triangle_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * std::abs((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

}  // namespace

double dtw_distance(const Eigen::Ref<const Eigen::MatrixXd>& a,
                    const Eigen::Ref<const Eigen::MatrixXd>& b) {
  require_curve(a, "first curve");
  require_curve(b, "second curve");
  const Eigen::Index n = a.rows(), m = b.rows();
  const double inf = std::numeric_limits<double>::infinity();
  // Two rows of the cost table D and of the optimal path's length L (index j + 1; column 0 is
  // the border), so memory is O(m) for curves of thousands of samples.
  std::vector<double> d_prev(m + 1, inf), d_cur(m + 1, inf), l_prev(m + 1, 0), l_cur(m + 1, 0);
  d_prev[0] = 0;
  for (Eigen::Index i = 1; i <= n; ++i) {
    d_cur[0] = inf;
    for (Eigen::Index j = 1; j <= m; ++j) {
      const double cost = (a.row(i - 1) - b.row(j - 1)).norm();
      double best = d_prev[j - 1], length = l_prev[j - 1];
      if (d_prev[j] < best) best = d_prev[j], length = l_prev[j];
      if (d_cur[j - 1] < best) best = d_cur[j - 1], length = l_cur[j - 1];
      d_cur[j] = cost + best;
      l_cur[j] = length + 1;
    }
    std::swap(d_prev, d_cur);
    std::swap(l_prev, l_cur);
  }
  return d_prev[m] / l_prev[m];
}

Eigen::MatrixXd resample_uniform(const Eigen::Ref<const Eigen::MatrixXd>& curve,
                                 Eigen::Index samples) {
  require_curve(curve, "curve");
  require(samples >= 1, "lasa metrics: resampling needs >= 1 sample, got ", samples);
  Eigen::MatrixXd out(samples, curve.cols());
  const Eigen::Index last = curve.rows() - 1;
  for (Eigen::Index k = 0; k < samples; ++k) {
    if (last == 0) {
      out.row(k) = curve.row(0);
      continue;
    }
    const double s = samples == 1 ? 0.0
                                  : static_cast<double>(k) * static_cast<double>(last) /
                                        static_cast<double>(samples - 1);
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(s), last - 1);
    const double f = s - static_cast<double>(i);
    out.row(k) = (1 - f) * curve.row(i) + f * curve.row(i + 1);
  }
  return out;
}

double swept_error_area(const Eigen::Ref<const Eigen::MatrixXd>& reproduction,
                        const Eigen::Ref<const Eigen::MatrixXd>& demonstration) {
  require_curve(reproduction, "reproduction");
  require_curve(demonstration, "demonstration");
  const Eigen::MatrixXd r = resample_uniform(reproduction, demonstration.rows());
  double area = 0;
  for (Eigen::Index k = 0; k + 1 < demonstration.rows(); ++k) {
    const Eigen::Vector2d x0 = demonstration.row(k), x1 = demonstration.row(k + 1);
    const Eigen::Vector2d r0 = r.row(k), r1 = r.row(k + 1);
    area += triangle_area(x0, x1, r1) + triangle_area(x0, r1, r0);
  }
  return area;
}

double velocity_rms_error(const Eigen::Ref<const Eigen::MatrixXd>& predicted,
                          const Eigen::Ref<const Eigen::MatrixXd>& recorded) {
  require_curve(predicted, "predicted velocities");
  require_curve(recorded, "recorded velocities");
  require(predicted.rows() == recorded.rows(), "lasa metrics: ", predicted.rows(),
          " predicted velocities for ", recorded.rows(), " recorded ones");
  return std::sqrt((predicted - recorded).squaredNorm() / static_cast<double>(recorded.rows()));
}

double end_error(const Eigen::Ref<const Eigen::MatrixXd>& reproduction,
                 const Eigen::Ref<const Eigen::VectorXd>& goal) {
  require_curve(reproduction, "reproduction");
  require(goal.size() == 2, "lasa metrics: the goal must have 2 entries, got ", goal.size());
  return (reproduction.row(reproduction.rows() - 1).transpose() - goal).norm();
}

}  // namespace ilosa::lasa
