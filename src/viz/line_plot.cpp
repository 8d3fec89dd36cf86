#include "viz/line_plot.hpp"

#include <cmath>
#include <vector>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"

namespace ilosa::viz {
namespace {

void validate_style(const LineStyle& style, const std::string& field) {
  require(style.width_px > 0 && style.width_px <= 20, field, " width_px: needs (0, 20], got ",
          style.width_px);
}

LegendGlyph glyph(const LineStyle& style) {
  return style.dashed ? LegendGlyph::kDashedLine : LegendGlyph::kLine;
}

}  // namespace

void draw_line(Axes& axes, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>& y, const LineStyle& style,
               const std::string& field) {
  validate_style(style, field);
  require(x.size() >= 2, field, ".x: needs at least 2 values, got ", x.size());
  require(y.size() == x.size(), field, ".y: needs ", x.size(), " values (as x), got ", y.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    require(std::isfinite(x(i)), field, ".x(", i, ") is not finite: ", x(i));
    require(std::isfinite(y(i)), field, ".y(", i, ") is not finite: ", y(i));
  }
  const Rgb color = style.color ? *style.color : colors::cycle(axes.take_cycle_index());
  const Eigen::VectorXd xs = x, ys = y;
  const DataBox box{{xs.minCoeff(), xs.maxCoeff()}, {ys.minCoeff(), ys.maxCoeff()}, true};
  axes.add_layer(box, [xs, ys, color, style](detail::Canvas& canvas, const Axes& ax) {
    std::vector<Eigen::Vector2d> pixels;
    pixels.reserve(static_cast<std::size_t>(xs.size()));
    for (Eigen::Index i = 0; i < xs.size(); ++i) pixels.push_back(ax.to_pixel(xs(i), ys(i)));
    canvas.polyline(pixels, color, style.width_px, style.dashed);
  });
  axes.add_legend_entry({style.label, color, glyph(style)});
}

void draw_vertical_line(Axes& axes, double x, const LineStyle& style) {
  validate_style(style, "vertical line");
  require(std::isfinite(x), "vertical line x is not finite: ", x);
  const Rgb color = style.color.value_or(colors::kGrey);
  axes.add_layer(std::nullopt, [x, color, style](detail::Canvas& canvas, const Axes& ax) {
    const PixelRect a = ax.plot_area();
    const double px = ax.to_pixel(x, 0).x();
    canvas.polyline({{px, a.y}, {px, a.y + a.height}}, color, style.width_px, style.dashed);
  });
  axes.add_legend_entry({style.label, color, glyph(style)});
}

void draw_horizontal_line(Axes& axes, double y, const LineStyle& style) {
  validate_style(style, "horizontal line");
  require(std::isfinite(y), "horizontal line y is not finite: ", y);
  const Rgb color = style.color.value_or(colors::kGrey);
  axes.add_layer(std::nullopt, [y, color, style](detail::Canvas& canvas, const Axes& ax) {
    const PixelRect a = ax.plot_area();
    const double py = ax.to_pixel(0, y).y();
    canvas.polyline({{a.x, py}, {a.x + a.width, py}}, color, style.width_px, style.dashed);
  });
  axes.add_legend_entry({style.label, color, glyph(style)});
}

}  // namespace ilosa::viz
