#include "viz/detail/canvas.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ilosa::viz::detail {
namespace {

constexpr int kShift = 4;  // OpenCV fixed-point bits: 1/16 pixel
constexpr double kOne = 1 << kShift;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar scalar(Rgb c) { return cv::Scalar(c.r, c.g, c.b); }
int thickness(double width_px) { return std::max(1, static_cast<int>(std::lround(width_px))); }

}  // namespace

Canvas::Canvas(int width, int height, Rgb background)
    : image_(height, width, CV_8UC3, scalar(background)) {}

void Canvas::set_clip(const PixelRect& rect) {
  const cv::Rect r =
      cv::Rect(rect.x, rect.y, rect.width, rect.height) & cv::Rect(0, 0, image_.cols, image_.rows);
  roi_ = image_(r);
  clipped_ = true;
  origin_ = Eigen::Vector2d(r.x, r.y);
}

void Canvas::clear_clip() {
  clipped_ = false;
  roi_ = cv::Mat();
  origin_.setZero();
}

cv::Point Canvas::fixed(const Eigen::Vector2d& p) const {
  // Far-away points (a line leaving the plot) are clamped so the fixed-point value fits an int;
  // OpenCV clips the segment to the image.
  constexpr double kLimit = 1e6;
  const double x = std::clamp(p.x() - origin_.x(), -kLimit, kLimit);
  const double y = std::clamp(p.y() - origin_.y(), -kLimit, kLimit);
  // Pixel centres are at integer coordinates in OpenCV; ours are at +0.5.
  return cv::Point(static_cast<int>(std::lround((x - 0.5) * kOne)),
                   static_cast<int>(std::lround((y - 0.5) * kOne)));
}

void Canvas::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb color, double width_px) {
  cv::line(target(), fixed(a), fixed(b), scalar(color), thickness(width_px), cv::LINE_AA, kShift);
}

void Canvas::polyline(const std::vector<Eigen::Vector2d>& points, Rgb color, double width_px,
                      bool dashed) {
  if (points.size() < 2) return;
  if (!dashed) {
    std::vector<cv::Point> pts;
    pts.reserve(points.size());
    for (const auto& p : points) pts.push_back(fixed(p));
    cv::polylines(target(), pts, false, scalar(color), thickness(width_px), cv::LINE_AA, kShift);
    return;
  }
  constexpr double kOn = 8, kOff = 5;
  double phase = 0;  // distance into the current on+off period
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d a = points[i - 1], d = points[i] - points[i - 1];
    const double length = d.norm();
    double s = 0;
    while (s < length) {
      const bool on = phase < kOn;
      const double step = std::min(length - s, on ? kOn - phase : kOn + kOff - phase);
      if (on) line(a + d * (s / length), a + d * ((s + step) / length), color, width_px);
      s += step;
      phase = std::fmod(phase + step, kOn + kOff);
    }
  }
}

void Canvas::fill_polygon(const std::vector<Eigen::Vector2d>& points, Rgb color) {
  std::vector<cv::Point> pts;
  for (const auto& p : points) pts.push_back(fixed(p));
  cv::fillConvexPoly(target(), pts, scalar(color), cv::LINE_AA, kShift);
}

void Canvas::circle(const Eigen::Vector2d& center, double radius_px, Rgb color, double width_px) {
  cv::circle(target(), fixed(center), static_cast<int>(std::lround(radius_px * kOne)),
             scalar(color), width_px < 0 ? cv::FILLED : thickness(width_px), cv::LINE_AA, kShift);
}

void Canvas::ellipse(const Eigen::Vector2d& center, const Eigen::Vector2d& semi_axes_px,
                     double angle_deg, Rgb color, double width_px) {
  const cv::Size axes(static_cast<int>(std::lround(semi_axes_px.x() * kOne)),
                      static_cast<int>(std::lround(semi_axes_px.y() * kOne)));
  cv::ellipse(target(), fixed(center), axes, angle_deg, 0, 360, scalar(color),
              width_px < 0 ? cv::FILLED : thickness(width_px), cv::LINE_AA, kShift);
}

void Canvas::rectangle(const PixelRect& rect, Rgb color, int width_px) {
  const cv::Point a(rect.x - static_cast<int>(origin_.x()), rect.y - static_cast<int>(origin_.y()));
  const cv::Point b(a.x + rect.width - 1, a.y + rect.height - 1);
  cv::rectangle(target(), a, b, scalar(color), width_px < 0 ? cv::FILLED : width_px, cv::LINE_8);
}

void Canvas::set_pixel(int x, int y, Rgb color) {
  x -= static_cast<int>(origin_.x());
  y -= static_cast<int>(origin_.y());
  cv::Mat& t = target();
  if (x < 0 || y < 0 || x >= t.cols || y >= t.rows) return;
  t.at<cv::Vec3b>(y, x) = cv::Vec3b(color.r, color.g, color.b);
}

Eigen::Vector2i Canvas::text_size(const std::string& text, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  return {size.width, size.height + baseline};
}

void Canvas::text(const std::string& text, const Eigen::Vector2d& anchor, Align horizontal,
                  Align vertical, double scale, Rgb color, bool vertical_text) {
  if (text.empty()) return;
  // The text is drawn as a coverage mask (anti-aliased), rotated if vertical, then blended in.
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  constexpr int kPad = 2;
  cv::Mat mask(size.height + baseline + 2 * kPad, size.width + 2 * kPad, CV_8UC1, cv::Scalar(0));
  cv::putText(mask, text, cv::Point(kPad, kPad + size.height), kFont, scale, cv::Scalar(255), 1,
              cv::LINE_AA);
  if (vertical_text) cv::rotate(mask, mask, cv::ROTATE_90_COUNTERCLOCKWISE);
  const auto offset = [](Align a, int extent) {
    return a == Align::kStart ? 0.0 : a == Align::kCenter ? -0.5 * extent : -1.0 * extent;
  };
  const int x0 = static_cast<int>(std::lround(anchor.x() + offset(horizontal, mask.cols)));
  const int y0 = static_cast<int>(std::lround(anchor.y() + offset(vertical, mask.rows)));
  cv::Mat& t = target();
  const int ox = static_cast<int>(origin_.x()), oy = static_cast<int>(origin_.y());
  for (int r = 0; r < mask.rows; ++r) {
    const int y = y0 + r - oy;
    if (y < 0 || y >= t.rows) continue;
    for (int c = 0; c < mask.cols; ++c) {
      const int x = x0 + c - ox;
      const int a = mask.at<std::uint8_t>(r, c);
      if (a == 0 || x < 0 || x >= t.cols) continue;
      cv::Vec3b& p = t.at<cv::Vec3b>(y, x);
      const int rgb[3] = {color.r, color.g, color.b};
      for (int k = 0; k < 3; ++k)
        p[k] = static_cast<std::uint8_t>((p[k] * (255 - a) + rgb[k] * a + 127) / 255);
    }
  }
}

}  // namespace ilosa::viz::detail
