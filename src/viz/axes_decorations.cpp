// Axes::render: grid, layers (clipped to the plot area), then frame, ticks, labels, title,
// legend and colour bar on top.
#include <algorithm>
#include <vector>

#include "viz/detail/canvas.hpp"
#include "viz/detail/layout.hpp"
#include "viz/figure.hpp"

namespace ilosa::viz {
namespace {

using detail::Align;
using detail::Canvas;

void draw_legend(Canvas& canvas, const PixelRect& area, const std::vector<LegendEntry>& entries,
                 LegendPosition position) {
  if (entries.empty() || position == LegendPosition::kNone) return;
  constexpr int kRow = 18, kGlyph = 22, kPad = 6;
  int text_width = 0;
  for (const auto& e : entries) {
    text_width = std::max(text_width, Canvas::text_size(e.label, detail::kLegendFont).x());
  }
  const int w = kPad * 3 + kGlyph + text_width;
  const int h = kPad * 2 + kRow * static_cast<int>(entries.size());
  const bool right =
      position == LegendPosition::kUpperRight || position == LegendPosition::kLowerRight;
  const bool upper =
      position == LegendPosition::kUpperRight || position == LegendPosition::kUpperLeft;
  const PixelRect box{right ? area.x + area.width - w - 8 : area.x + 8,
                      upper ? area.y + 8 : area.y + area.height - h - 8, w, h};
  canvas.rectangle(box, colors::kWhite, -1);
  canvas.rectangle(box, colors::kGrey, 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double cy = box.y + kPad + kRow * (i + 0.5);
    const Eigen::Vector2d a(box.x + kPad, cy), b(box.x + kPad + kGlyph, cy);
    switch (e.glyph) {
      case LegendGlyph::kLine:
        canvas.line(a, b, e.color, 2);
        break;
      case LegendGlyph::kDashedLine:
        canvas.polyline({a, b}, e.color, 2, true);
        break;
      case LegendGlyph::kMarker:
        canvas.circle(0.5 * (a + b), 4, e.color, -1);
        break;
      case LegendGlyph::kArrow:
        canvas.line(a, b - Eigen::Vector2d(5, 0), e.color, 2);
        canvas.fill_polygon({b, b + Eigen::Vector2d(-7, -4), b + Eigen::Vector2d(-7, 4)}, e.color);
        break;
    }
    canvas.text(e.label, {b.x() + kPad, cy}, Align::kStart, Align::kCenter, detail::kLegendFont,
                colors::kBlack);
  }
}

void draw_colorbar(Canvas& canvas, const ColorbarLayout& bar, int max_ticks) {
  const PixelRect& r = bar.bar;
  // One row per value: row i shows the value whose row_of is i + 0.5, so a known value's row
  // has exactly its colour.
  for (int row = 0; row < r.height; ++row) {
    const double t = r.height > 1 ? 1.0 - static_cast<double>(row) / (r.height - 1) : 0.5;
    const Rgb c = colormap_color(bar.scale.map, t);
    for (int x = r.x; x < r.x + r.width; ++x) canvas.set_pixel(x, r.y + row, c);
  }
  canvas.rectangle({r.x - 1, r.y - 1, r.width + 2, r.height + 2}, colors::kBlack, 1);
  const Range range{bar.scale.min, bar.scale.max};
  const auto values = nice_ticks(range, max_ticks);
  const double step = values.size() > 1 ? values[1] - values[0] : range.span();
  int label_width = 0;
  for (double v : values) {
    const double y = bar.row_of(v);
    canvas.line({r.x + r.width, y}, {r.x + r.width + detail::kTickLength, y}, colors::kBlack, 1);
    char buffer[64];
    const bool sci = std::max(std::abs(v), std::abs(step)) >= 1e4 ||
                     std::max(std::abs(v), std::abs(step)) < 1e-3;
    int decimals = 0;
    while (!sci && decimals < 6 &&
           std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
               1e-6) {
      ++decimals;
    }
    if (sci) {
      std::snprintf(buffer, sizeof buffer, "%.2g", v);
    } else {
      std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    }
    label_width = std::max(label_width, Canvas::text_size(buffer, detail::kTickFont).x());
    canvas.text(buffer, {r.x + r.width + detail::kTickLength + 3, y}, Align::kStart, Align::kCenter,
                detail::kTickFont, colors::kBlack);
  }
  canvas.text(bar.label,
              {r.x + r.width + detail::kTickLength + 8 + label_width, r.y + 0.5 * r.height},
              Align::kStart, Align::kCenter, detail::kLabelFont, colors::kBlack, true);
}

}  // namespace

void Axes::render(Canvas& canvas) const {
  const PixelRect a = plot_area();
  const auto xt = x_ticks();
  const auto yt = y_ticks();
  if (options_.grid) {
    for (const auto& t : xt)
      canvas.line({t.pixel, a.y}, {t.pixel, a.y + a.height}, colors::kLightGrey, 1);
    for (const auto& t : yt)
      canvas.line({a.x, t.pixel}, {a.x + a.width, t.pixel}, colors::kLightGrey, 1);
  }
  canvas.set_clip(a);
  for (const auto& layer : layers_) layer.draw(canvas, *this);
  canvas.clear_clip();

  canvas.rectangle({a.x - 1, a.y - 1, a.width + 2, a.height + 2}, colors::kBlack, 1);
  const double bottom = a.y + a.height + 1;
  for (const auto& t : xt) {
    canvas.line({t.pixel, bottom}, {t.pixel, bottom + detail::kTickLength}, colors::kBlack, 1);
    canvas.text(t.label, {t.pixel, bottom + detail::kTickLength + 3}, Align::kCenter, Align::kStart,
                detail::kTickFont, colors::kBlack);
  }
  int y_label_width = 0;
  for (const auto& t : yt) {
    canvas.line({a.x - 1 - detail::kTickLength, t.pixel}, {a.x - 1.0, t.pixel}, colors::kBlack, 1);
    canvas.text(t.label, {a.x - detail::kTickLength - 4.0, t.pixel}, Align::kEnd, Align::kCenter,
                detail::kTickFont, colors::kBlack);
    y_label_width = std::max(y_label_width, Canvas::text_size(t.label, detail::kTickFont).x());
  }
  canvas.text(options_.x_label, {a.x + 0.5 * a.width, bottom + detail::kTickLength + 20},
              Align::kCenter, Align::kStart, detail::kLabelFont, colors::kBlack);
  canvas.text(options_.y_label,
              {std::max<double>(panel_.x + 2, a.x - detail::kTickLength - 8 - y_label_width),
               a.y + 0.5 * a.height},
              Align::kEnd, Align::kCenter, detail::kLabelFont, colors::kBlack, true);
  canvas.text(options_.title, {a.x + 0.5 * a.width, a.y - 8.0}, Align::kCenter, Align::kEnd,
              detail::kTitleFont, colors::kBlack);
  draw_legend(canvas, a, legend_, options_.legend);
  if (const auto bar = colorbar()) draw_colorbar(canvas, *bar, options_.max_ticks);
}

}  // namespace ilosa::viz
