#pragma once
// The 3-D demonstration-like trajectory the GP benchmarks run on; compare_step_sklearn.py builds
// the same points with the same formula so that both sides see identical data.
#include <cmath>

#include <Eigen/Core>

namespace ilosa::bench {

/// N points along a wavy 0.6 m path in front of the robot, attractor-distance-like targets.
inline void benchmark_trajectory(int n, Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
  X.resize(n, 3);
  Y.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    X.row(i) << 0.4 + 0.3 * s, 0.25 * std::sin(3.0 * s), 0.35 + 0.1 * std::cos(5.0 * s);
  }
  for (int i = 0; i < n; ++i) {
    const int ahead = std::min(n - 1, i + 2);
    Y.row(i) = X.row(ahead) - X.row(i);
  }
}

}  // namespace ilosa::bench
