// Heat maps: every pixel of the plot area inside the grid's rectangle gets the colour of the
// field at its centre (bilinear between grid values, or the nearest value).
#include "viz/heat_map.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"

namespace ilosa::viz {
namespace {

double sample(const GridScalarField& f, double x, double y, bool interpolate) {
  const auto locate = [](const Eigen::VectorXd& v, double p) -> std::pair<Eigen::Index, double> {
    if (p <= v(0)) return {0, 0.0};
    if (p >= v(v.size() - 1)) return {v.size() - 2, 1.0};
    const auto it = std::upper_bound(v.data(), v.data() + v.size(), p);
    const Eigen::Index i = std::max<Eigen::Index>(0, (it - v.data()) - 1);
    return {i, (p - v(i)) / (v(i + 1) - v(i))};
  };
  auto [j, wx] = locate(f.x, x);
  auto [i, wy] = locate(f.y, y);
  if (!interpolate) {
    wx = wx < 0.5 ? 0.0 : 1.0;
    wy = wy < 0.5 ? 0.0 : 1.0;
  }
  const auto& m = f.values;
  return (1 - wy) * ((1 - wx) * m(i, j) + wx * m(i, j + 1)) +
         wy * ((1 - wx) * m(i + 1, j) + wx * m(i + 1, j + 1));
}

}  // namespace

void HeatMapOptions::validate() const {
  require(samples_x >= 2 && samples_x <= 2000, "heat map samples_x: needs 2 … 2000, got ",
          samples_x);
  require(samples_y >= 2 && samples_y <= 2000, "heat map samples_y: needs 2 … 2000, got ",
          samples_y);
  if (value_range) value_range->validate("heat map value_range");
}

void draw_heat_map(Axes& axes, const PlaneScalarFunction& f, const Range& x, const Range& y,
                   HeatMapOptions options) {
  options.validate();
  x.validate("heat map x range");
  y.validate("heat map y range");
  if (!axes.options().x_range) axes.options().x_range = x;
  if (!axes.options().y_range) axes.options().y_range = y;
  draw_heat_map(axes, sample_scalar_field(f, x, y, options.samples_x, options.samples_y), options);
}

void draw_heat_map(Axes& axes, const GridScalarField& field, HeatMapOptions options) {
  options.validate();
  field.validate("heat map");
  if (options.value_range) {
    options.scale.min = options.value_range->min;
    options.scale.max = options.value_range->max;
  } else {
    options.scale.min = field.values.minCoeff();
    options.scale.max = field.values.maxCoeff();
    if (!(options.scale.max > options.scale.min)) {
      // A constant field still gets a valid bar around its value.
      const double half = options.scale.min == 0 ? 0.5 : 0.05 * std::abs(options.scale.min);
      options.scale.min -= half;
      options.scale.max += half;
    }
  }
  options.scale.validate("heat map scale");
  const Eigen::Index nx = field.x.size(), ny = field.y.size();
  const DataBox box{{field.x(0), field.x(nx - 1)}, {field.y(0), field.y(ny - 1)}, false};
  const ColorScale scale = options.scale;
  const bool interpolate = options.interpolate;
  axes.add_layer(box, [field, scale, interpolate](detail::Canvas& canvas, const Axes& ax) {
    const PixelRect a = ax.plot_area();
    const double x0 = field.x(0), x1 = field.x(field.x.size() - 1);
    const double y0 = field.y(0), y1 = field.y(field.y.size() - 1);
    // The mapping is affine: data = origin + pixel-centre offset × step (no per-pixel lookup
    // of the layout).
    const Eigen::Vector2d origin = ax.to_data(a.x, a.y);
    const double step_x = 1 / ax.x_scale(), step_y = -1 / ax.y_scale();
    for (int py = a.y; py < a.y + a.height; ++py) {
      const double dy = origin.y() + (py - a.y + 0.5) * step_y;
      if (dy < y0 || dy > y1) continue;
      for (int px = a.x; px < a.x + a.width; ++px) {
        const double dx = origin.x() + (px - a.x + 0.5) * step_x;
        if (dx < x0 || dx > x1) continue;
        canvas.set_pixel(px, py, scale.color(sample(field, dx, dy, interpolate)));
      }
    }
  });
  if (options.colorbar) axes.set_colorbar(scale, options.colorbar_label);
}

}  // namespace ilosa::viz
