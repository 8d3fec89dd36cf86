#pragma once
// Fields sampled on regular grids: the plain-array form every renderer accepts, so a caller
// that has no callable (a report reading an experiment's output) can still draw a field.
// Value (i, j) is at (x(j), y(i)): rows follow y, columns follow x, as in an image.
#include <functional>
#include <string>

#include <Eigen/Core>

#include "viz/figure.hpp"

namespace ilosa::viz {

/// A planar vector field f(x, y) → (f_x, f_y), e.g. the attractor force K_s Δx in newtons.
using PlaneVectorFunction = std::function<Eigen::Vector2d(double x, double y)>;
/// A planar scalar field, e.g. the attractor GP's variance.
using PlaneScalarFunction = std::function<double(double x, double y)>;

/// A 2-D vector field on a grid: u(i, j), v(i, j) at (x(j), y(i)).
struct GridVectorField {
  Eigen::VectorXd x;  ///< strictly increasing, at least 2 values
  Eigen::VectorXd y;  ///< strictly increasing, at least 2 values
  Eigen::MatrixXd u;  ///< y.size() × x.size(), component along x
  Eigen::MatrixXd v;  ///< y.size() × x.size(), component along y
  /// Sizes agree, coordinates increase, values are finite; InvalidInput naming `field`.
  void validate(const std::string& field = "vector field") const;
  /// Bilinear interpolation (clamped at the border).
  Eigen::Vector2d at(double px, double py) const;
};

/// A scalar field on a grid: values(i, j) at (x(j), y(i)).
struct GridScalarField {
  Eigen::VectorXd x;
  Eigen::VectorXd y;
  Eigen::MatrixXd values;  ///< y.size() × x.size()
  void validate(const std::string& field = "scalar field") const;
};

/// `n` evenly spaced values from range.min to range.max (n ≥ 2).
Eigen::VectorXd linspace(const Range& range, int n);

/// Samples f on an nx × ny grid over the ranges; InvalidInput naming `field` if f returns a
/// non-finite value (with the point).
GridVectorField sample_vector_field(const PlaneVectorFunction& f, const Range& x, const Range& y,
                                    int nx, int ny, const std::string& field = "vector field");
GridScalarField sample_scalar_field(const PlaneScalarFunction& f, const Range& x, const Range& y,
                                    int nx, int ny, const std::string& field = "scalar field");

}  // namespace ilosa::viz
