// Axes: the data-to-pixel mapping (ranges, margins, equal aspect) and the layer list.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"
#include "viz/detail/layout.hpp"
#include "viz/figure.hpp"

namespace ilosa::viz {
namespace {
std::vector<Tick> make_ticks(const Range& range, int max_ticks, double pixel_min,
                             double pixel_per_unit);
}  // namespace

Axes::Axes(PixelRect panel, AxesOptions options) : panel_(panel), options_(std::move(options)) {}

void Axes::add_layer(std::optional<DataBox> bounds, DrawFunction draw) {
  if (bounds) {
    // A zero-width extent (one point) is fine: fitting widens it.
    for (const Range* r : {&bounds->x, &bounds->y}) {
      require(std::isfinite(r->min) && std::isfinite(r->max) && r->min <= r->max,
              "layer extent: needs finite min <= max, got ", r->min, ":", r->max);
    }
  }
  layers_.push_back({bounds, std::move(draw)});
}

void Axes::add_legend_entry(LegendEntry entry) {
  if (!entry.label.empty()) legend_.push_back(std::move(entry));
}

void Axes::set_colorbar(ColorScale scale, std::string label) {
  scale.validate("colour bar scale");
  colorbar_scale_ = scale;
  colorbar_label_ = std::move(label);
}

Range Axes::fitted(bool x_axis) const {
  const auto& given = x_axis ? options_.x_range : options_.y_range;
  if (given) {
    given->validate(x_axis ? "axes x_range" : "axes y_range");
    return *given;
  }
  bool any = false, pad = false;
  Range r;
  for (const auto& layer : layers_) {
    if (!layer.bounds) continue;
    const Range& b = x_axis ? layer.bounds->x : layer.bounds->y;
    r = any ? Range{std::min(r.min, b.min), std::max(r.max, b.max)} : b;
    pad = pad || layer.bounds->pad;
    any = true;
  }
  if (!any) return {0, 1};
  if (!(r.span() > 0)) {
    const double half = r.min == 0 ? 0.5 : 0.1 * std::abs(r.min);
    return {r.min - half, r.max + half};
  }
  if (pad) return {r.min - 0.05 * r.span(), r.max + 0.05 * r.span()};
  return r;
}

Range Axes::x_range() const { return fitted(true); }
Range Axes::y_range() const { return fitted(false); }

PixelRect Axes::raw_plot_area() const {
  const int top = options_.title.empty() ? detail::kMarginTop : detail::kMarginTopTitle;
  const int right = detail::kMarginRight + (colorbar_scale_ ? detail::kColorbarMargin : 0);
  // Room for the widest y tick label and the rotated y label beside it: a fixed margin clipped
  // the label of an axis with long tick labels ("-0.0250"). The labels depend on the range only.
  int left = detail::kMarginLeft;
  if (!options_.y_label.empty()) {
    int widest = 0;
    for (const Tick& t : make_ticks(y_range(), options_.max_ticks, 0.0, 1.0))
      widest = std::max(widest, detail::Canvas::text_size(t.label, detail::kTickFont).x());
    const int label = detail::Canvas::text_size(options_.y_label, detail::kLabelFont).y();
    left = std::max(left, widest + detail::kTickLength + 8 + label + 6);
  }
  PixelRect r{panel_.x + left, panel_.y + top, panel_.width - left - right,
              panel_.height - top - detail::kMarginBottom};
  require(r.width >= 20 && r.height >= 20, "axes panel ", panel_.width, " x ", panel_.height,
          " px is too small for its margins");
  return r;
}

PixelRect Axes::plot_area() const {
  PixelRect r = raw_plot_area();
  if (!options_.equal_aspect) return r;
  // One data unit gets the same number of pixels along x and y; the area is centred.
  const Range x = x_range(), y = y_range();
  const double scale = std::min(r.width / x.span(), r.height / y.span());
  const int w = std::max(1, static_cast<int>(std::lround(scale * x.span())));
  const int h = std::max(1, static_cast<int>(std::lround(scale * y.span())));
  return {r.x + (r.width - w) / 2, r.y + (r.height - h) / 2, std::min(w, r.width),
          std::min(h, r.height)};
}

double Axes::x_scale() const { return plot_area().width / x_range().span(); }
double Axes::y_scale() const { return plot_area().height / y_range().span(); }

Eigen::Vector2d Axes::to_pixel(double x, double y) const {
  const PixelRect a = plot_area();
  const Range xr = x_range(), yr = y_range();
  return {a.x + (x - xr.min) / xr.span() * a.width,
          a.y + a.height - (y - yr.min) / yr.span() * a.height};
}

Eigen::Vector2d Axes::to_data(double px, double py) const {
  const PixelRect a = plot_area();
  const Range xr = x_range(), yr = y_range();
  return {xr.min + (px - a.x) / a.width * xr.span(),
          yr.min + (a.y + a.height - py) / a.height * yr.span()};
}

namespace {

// Enough decimals to tell neighbouring ticks apart (a step of 0.25 needs two).
std::string format_tick(double value, double step) {
  int decimals = 0;
  while (decimals < 8 && std::abs(step * std::pow(10.0, decimals) -
                                  std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  const double magnitude = std::max(std::abs(value), step);
  char buffer[64];
  if (magnitude >= 1e5 || magnitude < 1e-4) {
    std::snprintf(buffer, sizeof buffer, "%.2g", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

std::vector<Tick> make_ticks(const Range& range, int max_ticks, double pixel_min,
                             double pixel_per_unit) {
  const auto values = nice_ticks(range, max_ticks);
  const double step = values.size() > 1 ? values[1] - values[0] : range.span();
  std::vector<Tick> ticks;
  for (double v : values) {
    ticks.push_back({v, pixel_min + (v - range.min) * pixel_per_unit, format_tick(v, step)});
  }
  return ticks;
}

}  // namespace

std::vector<Tick> Axes::x_ticks() const {
  const PixelRect a = plot_area();
  return make_ticks(x_range(), options_.max_ticks, a.x, x_scale());
}

std::vector<Tick> Axes::y_ticks() const {
  const PixelRect a = plot_area();
  return make_ticks(y_range(), options_.max_ticks, a.y + a.height, -y_scale());
}

std::optional<ColorbarLayout> Axes::colorbar() const {
  if (!colorbar_scale_) return std::nullopt;
  // Beside the plot area (which equal aspect may have narrowed), not at the panel's edge.
  const PixelRect a = plot_area();
  ColorbarLayout layout;
  layout.bar = {a.x + a.width + detail::kColorbarGap, a.y, detail::kColorbarWidth, a.height};
  layout.scale = *colorbar_scale_;
  layout.label = colorbar_label_;
  return layout;
}

}  // namespace ilosa::viz
