#pragma once
// Figures with real axes: a Figure is a grid of Axes panels; each Axes maps data coordinates
// (metres, seconds, …) to pixels and carries ticks, tick labels, axis labels with units, a
// title, a legend and optionally a colour bar. Renderers (vector_field.hpp, heat_map.hpp,
// trajectories.hpp, ellipses.hpp, line_plot.hpp) add layers to an Axes; nothing is drawn until
// Figure::render(), so the data ranges can be fitted to every layer first.
//
//   Figure figure;                       // 800 × 600 px, one panel
//   Axes& ax = figure.axes();
//   ax.options().title = "attractor force"; ax.options().x_label = "x [m]";
//   draw_vector_field(ax, [](double x, double y) { return Eigen::Vector2d(-x, -y); },
//                     {-1, 1}, {-1, 1});
//   figure.save_png("field.png");  // atomic; identical input → identical bytes
//
// Drawing is anti-aliased (OpenCV, inside the .cpp files only); PNG encoding has no time stamp
// or other varying metadata, so the bytes depend on the input alone.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "viz/color.hpp"

namespace ilosa::viz {

namespace detail {
class Canvas;  // the OpenCV image a layer draws into (src/viz/detail/canvas.hpp)
}

/// A closed interval of data values.
struct Range {
  double min = 0;
  double max = 1;
  double span() const { return max - min; }
  /// Requires finite min < max; InvalidInput naming `field` and both values.
  void validate(const std::string& field) const;
};

/// "x0:x1" → Range; InvalidInput naming `field` and the text if it is not two finite numbers
/// with x0 < x1.
Range parse_range(const std::string& text, const std::string& field);

/// A rectangle in pixels (x to the right, y down, as in the image).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(double px, double py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

/// A tick: its data value, its pixel coordinate along the axis and its label.
struct Tick {
  double value = 0;
  double pixel = 0;
  std::string label;
};

/// "Nice" tick values (1, 2, 2.5, 5 × 10^k steps) inside `range`, at most `max_ticks` of them.
std::vector<double> nice_ticks(const Range& range, int max_ticks);

/// How a legend entry is drawn.
enum class LegendGlyph { kLine, kDashedLine, kMarker, kArrow };

struct LegendEntry {
  std::string label;
  Rgb color;
  LegendGlyph glyph = LegendGlyph::kLine;
};

enum class LegendPosition { kUpperRight, kUpperLeft, kLowerRight, kLowerLeft, kNone };

/// Where a colour bar is drawn and what it shows (for tests and for callers placing notes).
struct ColorbarLayout {
  PixelRect bar;  ///< the coloured strip; `scale.max` at its top row, `scale.min` at its bottom
  ColorScale scale;
  std::string label;
  /// The pixel row (image y) of `value` along the bar.
  double row_of(double value) const;
};

/// Data extent of a layer, used when a range is not given.
struct DataBox {
  Range x, y;
  bool pad = true;  ///< fitted ranges get a 5 % margin (false: images that fill the plot)
};

/// Options of one panel; every field may be changed until the figure is rendered.
struct AxesOptions {
  std::string title;
  std::string x_label;  ///< with its unit, e.g. "x [m]"
  std::string y_label;
  std::optional<Range> x_range;  ///< empty: fitted to the layers (5 % padding)
  std::optional<Range> y_range;
  bool equal_aspect = false;  ///< one metre is as long in x as in y (fields, trajectories)
  int max_ticks = 6;          ///< per axis, at least 2
  bool grid = true;           ///< light grid lines at the ticks
  LegendPosition legend = LegendPosition::kUpperRight;
};

/// One panel: data-to-pixel mapping, decorations and the layers drawn in it.
class Axes {
 public:
  /// A drawing step of a renderer: called at render time with the final mapping.
  using DrawFunction = std::function<void(detail::Canvas&, const Axes&)>;

  Axes(PixelRect panel, AxesOptions options);
  Axes(const Axes&) = delete;
  Axes& operator=(const Axes&) = delete;

  AxesOptions& options() { return options_; }
  const AxesOptions& options() const { return options_; }

  // Layout, valid at any time for the layers added so far.
  /// The data ranges shown (given in the options or fitted to the layers).
  Range x_range() const;
  Range y_range() const;
  /// The panel (the whole cell of the figure grid) and the plot area inside its margins.
  const PixelRect& panel() const { return panel_; }
  PixelRect plot_area() const;
  /// Image coordinates (sub-pixel) of the data point (x, y); y grows upwards in data.
  Eigen::Vector2d to_pixel(double x, double y) const;
  /// Data coordinates of an image point (inverse of to_pixel).
  Eigen::Vector2d to_data(double px, double py) const;
  /// Pixels per data unit along x and along y.
  double x_scale() const;
  double y_scale() const;
  std::vector<Tick> x_ticks() const;
  std::vector<Tick> y_ticks() const;
  /// The colour bar, if a renderer asked for one.
  std::optional<ColorbarLayout> colorbar() const;

  // Used by the renderers.
  /// Adds a layer drawn in order of addition, clipped to the plot area. `bounds` (if any) take
  /// part in fitting the ranges.
  void add_layer(std::optional<DataBox> bounds, DrawFunction draw);
  void add_legend_entry(LegendEntry entry);
  /// The next index into colors::cycle for a line without its own colour (0, 1, 2, …).
  int take_cycle_index() { return cycle_index_++; }
  /// Shows `scale` as a colour bar at the right of the plot area (the last call wins).
  void set_colorbar(ColorScale scale, std::string label);

  /// Draws the layers and then the decorations into `canvas` (called by Figure::render).
  void render(detail::Canvas& canvas) const;

 private:
  struct Layer {
    std::optional<DataBox> bounds;
    DrawFunction draw;
  };
  Range fitted(bool x_axis) const;
  PixelRect raw_plot_area() const;

  PixelRect panel_;
  AxesOptions options_;
  std::vector<Layer> layers_;
  std::vector<LegendEntry> legend_;
  std::optional<ColorScale> colorbar_scale_;
  std::string colorbar_label_;
  int cycle_index_ = 0;
};

/// An RGB image, row-major, 3 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  /// The colour at column x, row y (both checked; InvalidInput when outside).
  Rgb at(int x, int y) const;
};

/// PNG bytes of `image` (deterministic: no time stamps, fixed compression settings).
std::string encode_png(const Image& image);
/// Writes encode_png(image) to `path` atomically; InvalidInput naming the path on failure.
void save_png(const Image& image, const std::string& path);

struct FigureOptions {
  int width_px = 800;   ///< of the whole figure, at least 100
  int height_px = 600;  ///< at least 100
  int rows = 1;         ///< panels, laid out in a grid of equal cells
  int cols = 1;
  std::string title;  ///< above all panels (empty: none)
  Rgb background = colors::kWhite;
  /// Checks sizes; InvalidInput naming the field and value.
  void validate() const;
};

class Figure {
 public:
  explicit Figure(FigureOptions options = {});
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;
  ~Figure();

  /// The panel in row `row`, column `col` (InvalidInput if outside the grid).
  Axes& axes(int row = 0, int col = 0);
  const Axes& axes(int row = 0, int col = 0) const;
  const FigureOptions& options() const { return options_; }

  Image render() const;
  /// render() then save_png (atomic).
  void save_png(const std::string& path) const;

 private:
  FigureOptions options_;
  std::vector<std::unique_ptr<Axes>> axes_;
};

}  // namespace ilosa::viz
