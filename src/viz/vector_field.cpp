// Arrows (pivot at the grid node, length and colour by magnitude) and streamlines.
#include "viz/vector_field.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"

namespace ilosa::viz {
namespace {

double max_magnitude(const GridVectorField& f) {
  return std::sqrt((f.u.array().square() + f.v.array().square()).maxCoeff());
}

// One arrow centred on `center` (pixels) along the pixel direction `dir` (unit), `length` px.
void draw_arrow(detail::Canvas& canvas, const Eigen::Vector2d& center, const Eigen::Vector2d& dir,
                double length, Rgb color, double width) {
  if (length < 2) {
    canvas.circle(center, 1, color, -1);
    return;
  }
  const Eigen::Vector2d tail = center - 0.5 * length * dir, tip = center + 0.5 * length * dir;
  const double head = std::min(0.4 * length, 3.0 + 2.5 * width);
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const Eigen::Vector2d base = tip - head * dir;
  canvas.line(tail, base, color, width);
  canvas.fill_polygon({tip, base + 0.45 * head * normal, base - 0.45 * head * normal}, color);
}

// Streamline through `seed` (data), forward and backward, with midpoint steps of `h` (data
// units along the unit direction); stops outside the grid or where the field vanishes.
std::vector<Eigen::Vector2d> trace(const GridVectorField& f, const Eigen::Vector2d& seed, double h,
                                   double tiny) {
  const auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= f.x(0) && p.x() <= f.x(f.x.size() - 1) && p.y() >= f.y(0) &&
           p.y() <= f.y(f.y.size() - 1);
  };
  const auto direction = [&](const Eigen::Vector2d& p, Eigen::Vector2d& d) {
    d = f.at(p.x(), p.y());
    const double n = d.norm();
    if (!(n > tiny)) return false;
    d /= n;
    return true;
  };
  constexpr int kSteps = 400;
  std::vector<Eigen::Vector2d> backward, forward;
  for (int sign : {-1, 1}) {
    auto& out = sign < 0 ? backward : forward;
    Eigen::Vector2d p = seed, d, dm;
    for (int k = 0; k < kSteps; ++k) {
      if (!direction(p, d)) break;
      const Eigen::Vector2d mid = p + 0.5 * sign * h * d;
      if (!inside(mid) || !direction(mid, dm)) break;
      const Eigen::Vector2d next = p + sign * h * dm;
      if (!inside(next)) break;
      // A sink: the direction reverses within a step.
      if (d.dot(dm) < 0) break;
      p = next;
      out.push_back(p);
    }
  }
  std::vector<Eigen::Vector2d> line(backward.rbegin(), backward.rend());
  line.push_back(seed);
  line.insert(line.end(), forward.begin(), forward.end());
  return line;
}

}  // namespace

void VectorFieldOptions::validate() const {
  require(arrows_x >= 2 && arrows_x <= 400, "vector field arrows_x: needs 2 … 400, got ", arrows_x);
  require(arrows_y >= 2 && arrows_y <= 400, "vector field arrows_y: needs 2 … 400, got ", arrows_y);
  require(max_arrow_cell_fraction > 0 && max_arrow_cell_fraction <= 3,
          "vector field max_arrow_cell_fraction: needs (0, 3], got ", max_arrow_cell_fraction);
  require(line_width_px > 0 && line_width_px <= 20,
          "vector field line_width_px: needs (0, 20], got ", line_width_px);
  if (magnitude_range) magnitude_range->validate("vector field magnitude_range");
  require(streamline_seeds_per_axis >= 1 && streamline_seeds_per_axis <= 100,
          "vector field streamline_seeds_per_axis: needs 1 … 100, got ", streamline_seeds_per_axis);
}

void draw_vector_field(Axes& axes, const PlaneVectorFunction& f, const Range& x, const Range& y,
                       const VectorFieldOptions& options) {
  options.validate();
  x.validate("vector field x range");
  y.validate("vector field y range");
  if (!axes.options().x_range) axes.options().x_range = x;
  if (!axes.options().y_range) axes.options().y_range = y;
  // Nodes at cell centres, so every arrow lies inside the ranges.
  const double hx = 0.5 * x.span() / options.arrows_x, hy = 0.5 * y.span() / options.arrows_y;
  draw_vector_field(axes,
                    sample_vector_field(f, {x.min + hx, x.max - hx}, {y.min + hy, y.max - hy},
                                        options.arrows_x, options.arrows_y),
                    options);
}

void draw_vector_field(Axes& axes, const GridVectorField& field,
                       const VectorFieldOptions& options) {
  options.validate();
  field.validate();
  const double peak = max_magnitude(field);
  const Range magnitudes = options.magnitude_range.value_or(Range{0, peak > 0 ? peak : 1});
  const ColorScale scale{magnitudes.min, magnitudes.max, options.colormap};
  const Eigen::Index nx = field.x.size(), ny = field.y.size();
  const double cell_x = (field.x(nx - 1) - field.x(0)) / (nx - 1);
  const double cell_y = (field.y(ny - 1) - field.y(0)) / (ny - 1);
  const DataBox box{{field.x(0) - 0.5 * cell_x, field.x(nx - 1) + 0.5 * cell_x},
                    {field.y(0) - 0.5 * cell_y, field.y(ny - 1) + 0.5 * cell_y},
                    false};
  axes.add_layer(box, [field, options, scale, cell_x, cell_y](detail::Canvas& canvas,
                                                              const Axes& ax) {
    if (options.streamlines) {
      const int n = options.streamline_seeds_per_axis;
      const double h = 0.25 * std::min(cell_x, cell_y);
      const double tiny = 1e-9 * std::max(std::abs(scale.max), 1e-300);
      const Eigen::Index nx = field.x.size(), ny = field.y.size();
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const Eigen::Vector2d seed(field.x(0) + (field.x(nx - 1) - field.x(0)) * (j + 0.5) / n,
                                     field.y(0) + (field.y(ny - 1) - field.y(0)) * (i + 0.5) / n);
          std::vector<Eigen::Vector2d> pixels;
          for (const auto& p : trace(field, seed, h, tiny)) {
            pixels.push_back(ax.to_pixel(p.x(), p.y()));
          }
          canvas.polyline(pixels, options.streamline_color, 1);
        }
      }
    }
    const double cell_px = std::min(cell_x * ax.x_scale(), cell_y * ax.y_scale());
    const double longest = options.max_arrow_cell_fraction * cell_px;
    const double reference = std::max(std::abs(scale.max), 1e-300);
    for (Eigen::Index i = 0; i < field.y.size(); ++i) {
      for (Eigen::Index j = 0; j < field.x.size(); ++j) {
        const Eigen::Vector2d f(field.u(i, j), field.v(i, j));
        const double magnitude = f.norm();
        // The arrow shows the force's direction (not distorted by the axes' aspect); image y
        // points down.
        const Eigen::Vector2d dir =
            magnitude > 0 ? Eigen::Vector2d(f.x(), -f.y()) / magnitude : Eigen::Vector2d(1, 0);
        const double length = longest * std::min(1.0, magnitude / reference);
        draw_arrow(canvas, ax.to_pixel(field.x(j), field.y(i)), dir, length, scale.color(magnitude),
                   options.line_width_px);
      }
    }
  });
  if (options.colorbar) axes.set_colorbar(scale, options.colorbar_label);
  axes.add_legend_entry({options.legend_label, scale.color(magnitudes.max), LegendGlyph::kArrow});
}

}  // namespace ilosa::viz
