#pragma once
// Matrix comparison that explains a failure: the worst entry, its index and both values.
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace ilosa::testing {

/// Passes if |a − b| ≤ abs_tol + rel_tol·|b| entry-wise.
inline ::testing::AssertionResult MatricesNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                               double abs_tol, double rel_tol = 0.0) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  double worst_excess = -1;
  Eigen::Index wi = 0, wj = 0;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double allowed = abs_tol + rel_tol * std::abs(b(i, j));
      const double excess = std::abs(a(i, j) - b(i, j)) - allowed;
      if (!(excess <= 0) && (excess > worst_excess || std::isnan(excess))) {
        worst_excess = std::isnan(excess) ? 1e300 : excess;
        wi = i;
        wj = j;
      }
    }
  }
  if (worst_excess < 0) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out.precision(17);
  out << "worst entry (" << wi << "," << wj << "): " << a(wi, wj) << " vs " << b(wi, wj)
      << ", difference " << a(wi, wj) - b(wi, wj) << " exceeds " << abs_tol << " + " << rel_tol
      << "*|b|";
  return ::testing::AssertionFailure() << out.str();
}

}  // namespace ilosa::testing
