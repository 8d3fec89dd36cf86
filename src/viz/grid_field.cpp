#include "viz/grid_field.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::viz {
namespace {

void validate_axis(const Eigen::VectorXd& v, const std::string& field) {
  require(v.size() >= 2, field, ": needs at least 2 grid values, got ", v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    require(std::isfinite(v(i)), field, "(", i, ") is not finite: ", v(i));
    require(i == 0 || v(i) > v(i - 1), field, " must increase: ", field, "(", i - 1,
            ") = ", v(i - 1), ", ", field, "(", i, ") = ", v(i));
  }
}

void validate_values(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols,
                     const std::string& field) {
  require(m.rows() == rows && m.cols() == cols, field, ": needs ", rows, " x ", cols,
          " (y by x), got ", m.rows(), " x ", m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      require(std::isfinite(m(i, j)), field, "(", i, ", ", j, ") is not finite: ", m(i, j));
    }
  }
}

// Index i and weight w with v(i) ≤ p ≤ v(i + 1), clamped to the grid.
std::pair<Eigen::Index, double> locate(const Eigen::VectorXd& v, double p) {
  if (p <= v(0)) return {0, 0.0};
  if (p >= v(v.size() - 1)) return {v.size() - 2, 1.0};
  const auto it = std::upper_bound(v.data(), v.data() + v.size(), p);
  const Eigen::Index i = std::max<Eigen::Index>(0, (it - v.data()) - 1);
  return {i, (p - v(i)) / (v(i + 1) - v(i))};
}

}  // namespace

void GridVectorField::validate(const std::string& field) const {
  validate_axis(x, field + ".x");
  validate_axis(y, field + ".y");
  validate_values(u, y.size(), x.size(), field + ".u");
  validate_values(v, y.size(), x.size(), field + ".v");
}

Eigen::Vector2d GridVectorField::at(double px, double py) const {
  const auto [j, wx] = locate(x, px);
  const auto [i, wy] = locate(y, py);
  const auto blend = [&, i = i, j = j, wx = wx, wy = wy](const Eigen::MatrixXd& m) {
    return (1 - wy) * ((1 - wx) * m(i, j) + wx * m(i, j + 1)) +
           wy * ((1 - wx) * m(i + 1, j) + wx * m(i + 1, j + 1));
  };
  return {blend(u), blend(v)};
}

void GridScalarField::validate(const std::string& field) const {
  validate_axis(x, field + ".x");
  validate_axis(y, field + ".y");
  validate_values(values, y.size(), x.size(), field + ".values");
}

Eigen::VectorXd linspace(const Range& range, int n) {
  range.validate("linspace range");
  require(n >= 2, "linspace: needs at least 2 points, got ", n);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = range.min + range.span() * i / (n - 1);
  return v;
}

GridVectorField sample_vector_field(const PlaneVectorFunction& f, const Range& x, const Range& y,
                                    int nx, int ny, const std::string& field) {
  require(static_cast<bool>(f), field, ": no function given");
  x.validate(field + " x range");
  y.validate(field + " y range");
  GridVectorField g;
  g.x = linspace(x, nx);
  g.y = linspace(y, ny);
  g.u.resize(ny, nx);
  g.v.resize(ny, nx);
  for (int i = 0; i < ny; ++i) {
    for (int j = 0; j < nx; ++j) {
      const Eigen::Vector2d value = f(g.x(j), g.y(i));
      require(value.allFinite(), field, " is not finite at (", g.x(j), ", ", g.y(i), "): (",
              value.x(), ", ", value.y(), ")");
      g.u(i, j) = value.x();
      g.v(i, j) = value.y();
    }
  }
  return g;
}

GridScalarField sample_scalar_field(const PlaneScalarFunction& f, const Range& x, const Range& y,
                                    int nx, int ny, const std::string& field) {
  require(static_cast<bool>(f), field, ": no function given");
  x.validate(field + " x range");
  y.validate(field + " y range");
  GridScalarField g;
  g.x = linspace(x, nx);
  g.y = linspace(y, ny);
  g.values.resize(ny, nx);
  for (int i = 0; i < ny; ++i) {
    for (int j = 0; j < nx; ++j) {
      const double value = f(g.x(j), g.y(i));
      require(std::isfinite(value), field, " is not finite at (", g.x(j), ", ", g.y(i),
              "): ", value);
      g.values(i, j) = value;
    }
  }
  return g;
}

}  // namespace ilosa::viz
