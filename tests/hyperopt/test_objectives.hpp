#pragma once
// Standard test functions and misbehaving objectives for the hyperopt tests.
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "hyperopt/bounds.hpp"
#include "hyperopt/objective.hpp"

namespace ilosa::hyperopt::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline Bounds box(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  return Bounds{lower, upper};
}

inline Bounds cube(int n, double lower, double upper) {
  return Bounds{Eigen::VectorXd::Constant(n, lower), Eigen::VectorXd::Constant(n, upper)};
}

/// Rosenbrock's valley in n dimensions: Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)², minimum 0 at 1.
class Rosenbrock final : public Objective {
 public:
  explicit Rosenbrock(int n = 2) : n_(n) {}
  int dimension() const override { return n_; }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    ++calls;
    double f = 0;
    g.setZero();
    for (int i = 0; i + 1 < n_; ++i) {
      const double a = x[i + 1] - x[i] * x[i];
      const double b = 1 - x[i];
      f += 100 * a * a + b * b;
      g[i] += -400 * a * x[i] - 2 * b;
      g[i + 1] += 200 * a;
    }
    return f;
  }
  int calls = 0;

 private:
  int n_;
};

/// Σ w_i (x_i − c_i)², with c placed outside the box in some coordinates so that the constrained
/// minimum lies on a bound.
class Quadratic final : public Objective {
 public:
  Quadratic(Eigen::VectorXd center, Eigen::VectorXd weights)
      : c_(std::move(center)), w_(std::move(weights)) {}
  explicit Quadratic(Eigen::VectorXd center)
      : c_(std::move(center)), w_(Eigen::VectorXd::Ones(c_.size())) {}
  int dimension() const override { return static_cast<int>(c_.size()); }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    ++calls;
    const Eigen::VectorXd d = x - c_;
    g = 2 * w_.cwiseProduct(d);
    return w_.dot(d.cwiseProduct(d));
  }
  int calls = 0;

 private:
  Eigen::VectorXd c_, w_;
};

/// A wrapped objective that is +infinity (or NaN) wherever `infeasible(x)` holds, like a GP
/// likelihood whose Cholesky factorisation fails in part of the box.
class WithInfeasibleRegion final : public Objective {
 public:
  WithInfeasibleRegion(Objective& inner, std::function<bool(const Eigen::VectorXd&)> infeasible,
                       double value = kInf)
      : inner_(inner), infeasible_(std::move(infeasible)), value_(value) {}
  int dimension() const override { return inner_.dimension(); }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    ++calls;
    if (infeasible_(x)) {
      g.setConstant(123.0);  // must be ignored
      return value_;
    }
    return inner_.evaluate(x, g);
  }
  int calls = 0;

 private:
  Objective& inner_;
  std::function<bool(const Eigen::VectorXd&)> infeasible_;
  double value_;
};

/// Throws std::runtime_error on call number `fail_at` (1-based) of the wrapped objective.
class ThrowsAt final : public Objective {
 public:
  ThrowsAt(Objective& inner, int fail_at) : inner_(inner), fail_at_(fail_at) {}
  int dimension() const override { return inner_.dimension(); }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    if (++calls == fail_at_) throw std::runtime_error("objective failed on purpose");
    return inner_.evaluate(x, g);
  }
  int calls = 0;

 private:
  Objective& inner_;
  int fail_at_;
};

/// Σ x_i²/20 − cos(2 x_i): global minimum −n at 0, local minima near every multiple of π.
class Wavy final : public Objective {
 public:
  explicit Wavy(int n) : n_(n) {}
  int dimension() const override { return n_; }
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    double f = 0;
    for (int i = 0; i < n_; ++i) {
      f += x[i] * x[i] / 20 - std::cos(2 * x[i]);
      g[i] = x[i] / 10 + 2 * std::sin(2 * x[i]);
    }
    return f;
  }

 private:
  int n_;
};

}  // namespace ilosa::hyperopt::testing
