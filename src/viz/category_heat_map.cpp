// Category heat maps drawn directly on the canvas: the numeric Axes of figure.hpp have no
// categorical ticks, and a cell here is a level pair, not a point of a plane.
#include "viz/category_heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"

namespace ilosa::viz {
namespace {

using detail::Align;
using detail::Canvas;

constexpr int kFigureTitleHeight = 34;
constexpr int kColorbarArea = 110;
constexpr int kPanelTitleHeight = 24;
constexpr double kLabelFont = 0.38;
constexpr double kCellFont = 0.36;

void validate_panel(const CategoryHeatMap& p, std::size_t index) {
  const std::string name = "category heat map " + std::to_string(index) + " ('" + p.title + "')";
  require(!p.rows.empty() && !p.columns.empty(), name, ": needs at least one row and one column");
  require(p.values.rows() == static_cast<Eigen::Index>(p.rows.size()) &&
              p.values.cols() == static_cast<Eigen::Index>(p.columns.size()),
          name, ": values are ", p.values.rows(), " x ", p.values.cols(), ", the labels ",
          p.rows.size(), " x ", p.columns.size());
  require(p.cell_text.empty() || p.cell_text.size() == p.rows.size() * p.columns.size(), name,
          ": cell_text has ", p.cell_text.size(), " entries, the grid ",
          p.rows.size() * p.columns.size());
}

// Black text on light cells, white on dark ones (relative luminance).
Rgb text_color_on(Rgb background) {
  const double luminance = 0.2126 * background.r + 0.7152 * background.g + 0.0722 * background.b;
  return luminance > 140 ? colors::kBlack : colors::kWhite;
}

// The longest label in pixels at the label font.
int widest(const std::vector<std::string>& labels) {
  int width = 0;
  for (const auto& l : labels) width = std::max(width, Canvas::text_size(l, kLabelFont).x());
  return width;
}

void draw_panel(Canvas& canvas, const CategoryHeatMap& p, const CategoryHeatMapOptions& o,
                const PixelRect& area) {
  canvas.text(p.title, {area.x + 0.5 * area.width, area.y + 0.5 * kPanelTitleHeight},
              Align::kCenter, Align::kCenter, 0.45, colors::kBlack);
  const int left = std::min(area.width / 2, widest(p.rows) + 30);
  const bool vertical_columns =
      widest(p.columns) * static_cast<int>(p.columns.size()) > (area.width - left) * 9 / 10;
  const int bottom = std::min(area.height / 2, (vertical_columns ? widest(p.columns) : 14) + 30);
  const PixelRect grid{area.x + left, area.y + kPanelTitleHeight, area.width - left - 8,
                       area.height - kPanelTitleHeight - bottom};
  const int n_rows = static_cast<int>(p.rows.size());
  const int n_cols = static_cast<int>(p.columns.size());
  for (int i = 0; i < n_rows; ++i) {
    for (int j = 0; j < n_cols; ++j) {
      const int x0 = grid.x + j * grid.width / n_cols, x1 = grid.x + (j + 1) * grid.width / n_cols;
      const int y0 = grid.y + i * grid.height / n_rows,
                y1 = grid.y + (i + 1) * grid.height / n_rows;
      const double value = p.values(i, j);
      const bool has_value = std::isfinite(value);
      const Rgb fill = has_value ? o.scale.color(value) : colors::kLightGrey;
      canvas.rectangle({x0, y0, x1 - x0, y1 - y0}, fill, -1);
      canvas.rectangle({x0, y0, x1 - x0, y1 - y0}, colors::kWhite, 1);
      std::string text;
      if (!p.cell_text.empty()) {
        text = p.cell_text[static_cast<std::size_t>(i * n_cols + j)];
      } else if (has_value) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, o.value_format, value);
        text = buffer;
      } else {
        text = "-";
      }
      if (Canvas::text_size(text, kCellFont).x() < x1 - x0 - 2)
        canvas.text(text, {0.5 * (x0 + x1), 0.5 * (y0 + y1)}, Align::kCenter, Align::kCenter,
                    kCellFont, text_color_on(fill));
    }
  }
  for (int i = 0; i < n_rows; ++i)
    canvas.text(p.rows[static_cast<std::size_t>(i)],
                {grid.x - 4.0, grid.y + (i + 0.5) * grid.height / n_rows}, Align::kEnd,
                Align::kCenter, kLabelFont, colors::kBlack);
  for (int j = 0; j < n_cols; ++j) {
    const double x = grid.x + (j + 0.5) * grid.width / n_cols;
    if (vertical_columns)
      canvas.text(p.columns[static_cast<std::size_t>(j)], {x, grid.y + grid.height + 4.0},
                  Align::kCenter, Align::kStart, kLabelFont, colors::kBlack, true);
    else
      canvas.text(p.columns[static_cast<std::size_t>(j)], {x, grid.y + grid.height + 4.0},
                  Align::kCenter, Align::kStart, kLabelFont, colors::kBlack);
  }
  canvas.text(p.x_label, {grid.x + 0.5 * grid.width, area.y + area.height - 6.0}, Align::kCenter,
              Align::kEnd, kLabelFont, colors::kGrey);
  canvas.text(p.y_label, {area.x + 8.0, grid.y + 0.5 * grid.height}, Align::kCenter, Align::kCenter,
              kLabelFont, colors::kGrey, true);
}

void draw_colorbar(Canvas& canvas, const CategoryHeatMapOptions& o, const PixelRect& area) {
  const PixelRect bar{area.x + 16, area.y + 20, 16, area.height - 40};
  for (int row = 0; row < bar.height; ++row) {
    const double t = 1.0 - (row + 0.5) / bar.height;
    canvas.rectangle({bar.x, bar.y + row, bar.width, 1},
                     o.scale.color(o.scale.min + t * (o.scale.max - o.scale.min)), -1);
  }
  canvas.rectangle(bar, colors::kBlack, 1);
  for (const double value : nice_ticks({o.scale.min, o.scale.max}, 6)) {
    const double y = bar.y + (1.0 - o.scale.normalized(value)) * bar.height;
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    canvas.line({bar.x + bar.width + 0.0, y}, {bar.x + bar.width + 4.0, y}, colors::kBlack, 1);
    canvas.text(text, {bar.x + bar.width + 7.0, y}, Align::kStart, Align::kCenter, kLabelFont,
                colors::kBlack);
  }
  canvas.text(o.colorbar_label, {area.x + area.width - 10.0, bar.y + 0.5 * bar.height},
              Align::kCenter, Align::kCenter, kLabelFont, colors::kBlack, true);
}

}  // namespace

void CategoryHeatMapOptions::validate() const {
  scale.validate("category heat map scale");
  require(panel_width_px >= 150 && panel_width_px <= 2000,
          "category heat map panel_width_px: needs 150 … 2000, got ", panel_width_px);
  require(panel_height_px >= 120 && panel_height_px <= 2000,
          "category heat map panel_height_px: needs 120 … 2000, got ", panel_height_px);
  require(cols >= 1 && cols <= 10, "category heat map cols: needs 1 … 10, got ", cols);
}

Image render_category_heat_maps(const std::vector<CategoryHeatMap>& panels,
                                const CategoryHeatMapOptions& options) {
  options.validate();
  require(!panels.empty(), "category heat map: no panel to draw");
  for (std::size_t k = 0; k < panels.size(); ++k) validate_panel(panels[k], k);
  const int cols = std::min<int>(options.cols, static_cast<int>(panels.size()));
  const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
  const int top = options.title.empty() ? 8 : kFigureTitleHeight;
  const int width = cols * options.panel_width_px + kColorbarArea;
  const int height = top + rows * options.panel_height_px;
  Canvas canvas(width, height, colors::kWhite);
  if (!options.title.empty())
    canvas.text(options.title, {0.5 * width, 0.5 * kFigureTitleHeight}, Align::kCenter,
                Align::kCenter, 0.55, colors::kBlack);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
    draw_panel(canvas, panels[k], options,
               {c * options.panel_width_px, top + r * options.panel_height_px,
                options.panel_width_px, options.panel_height_px});
  }
  draw_colorbar(
      canvas, options,
      {cols * options.panel_width_px, top, kColorbarArea, rows * options.panel_height_px});
  const cv::Mat& m = canvas.image();
  Image image;
  image.width = m.cols;
  image.height = m.rows;
  image.rgb.assign(m.data, m.data + m.total() * m.elemSize());
  return image;
}

}  // namespace ilosa::viz
