#pragma once
// Central differences of a scalar function of a vector, for the gradient tests: every test of an
// analytic gradient against finite differences differentiates its objective through this.
#include <functional>

#include <Eigen/Core>

namespace ilosa::testing {

/// (f(x + h e_i) − f(x − h e_i)) / 2h for every i; truncation error O(h²).
inline Eigen::VectorXd central_difference_gradient(
    const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x, double h) {
  Eigen::VectorXd gradient(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd plus = x, minus = x;
    plus(i) += h;
    minus(i) -= h;
    gradient(i) = (f(plus) - f(minus)) / (2 * h);
  }
  return gradient;
}

}  // namespace ilosa::testing
