#pragma once
// The OpenCV image that layers draw into (private to src/viz: never installed or included by
// a public header). Coordinates are image pixels as doubles (sub-pixel: drawn with OpenCV's
// fixed-point `shift`), everything anti-aliased. The image is RGB (OpenCV's drawing takes the
// colour in the matrix's channel order), converted to BGR only for the PNG encoder.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "viz/color.hpp"
#include "viz/figure.hpp"

namespace ilosa::viz::detail {

enum class Align { kStart, kCenter, kEnd };

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);

  /// Drawing is confined to `rect` until clear_clip().
  void set_clip(const PixelRect& rect);
  void clear_clip();

  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb color, double width_px);
  /// A polyline, optionally dashed (8 px on, 5 px off, continued across vertices).
  void polyline(const std::vector<Eigen::Vector2d>& points, Rgb color, double width_px,
                bool dashed = false);
  void fill_polygon(const std::vector<Eigen::Vector2d>& points, Rgb color);
  /// width_px < 0: filled.
  void circle(const Eigen::Vector2d& center, double radius_px, Rgb color, double width_px);
  /// Semi-axes in pixels, angle in degrees (image coordinates, clockwise from +x).
  void ellipse(const Eigen::Vector2d& center, const Eigen::Vector2d& semi_axes_px, double angle_deg,
               Rgb color, double width_px);
  /// width_px < 0: filled; drawn on pixel boundaries (no anti-aliasing needed).
  void rectangle(const PixelRect& rect, Rgb color, int width_px);
  void set_pixel(int x, int y, Rgb color);

  /// Text anchored at `anchor` (image pixels) with the given alignment of its box; vertical
  /// text reads bottom to top. `scale` is OpenCV's Hershey font scale.
  void text(const std::string& text, const Eigen::Vector2d& anchor, Align horizontal,
            Align vertical, double scale, Rgb color, bool vertical_text = false);
  /// Width and height (including descent) of `text` at `scale`.
  static Eigen::Vector2i text_size(const std::string& text, double scale);

  const cv::Mat& image() const { return image_; }

 private:
  cv::Mat& target() { return clipped_ ? roi_ : image_; }
  cv::Point fixed(const Eigen::Vector2d& p) const;  // image → target pixel, 4-bit sub-pixel

  cv::Mat image_;
  cv::Mat roi_;
  bool clipped_ = false;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
};

}  // namespace ilosa::viz::detail
