#include "viz/markers.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "viz/detail/canvas.hpp"
#include "viz/detail/markers.hpp"

namespace ilosa::viz {

namespace detail {

void draw_marker(Canvas& canvas, const Eigen::Vector2d& c, const MarkerStyle& s) {
  const double r = s.size_px, w = s.line_width_px;
  switch (s.shape) {
    case MarkerShape::kCircle:
      canvas.circle(c, r, s.color, w);
      break;
    case MarkerShape::kFilledCircle:
      canvas.circle(c, r, s.color, -1);
      break;
    case MarkerShape::kSquare:
      canvas.fill_polygon({c + Eigen::Vector2d(-r, -r), c + Eigen::Vector2d(r, -r),
                           c + Eigen::Vector2d(r, r), c + Eigen::Vector2d(-r, r)},
                          s.color);
      break;
    case MarkerShape::kCross:
      canvas.line(c + Eigen::Vector2d(-r, -r), c + Eigen::Vector2d(r, r), s.color, w);
      canvas.line(c + Eigen::Vector2d(-r, r), c + Eigen::Vector2d(r, -r), s.color, w);
      break;
    case MarkerShape::kTriangle:
      canvas.fill_polygon({c + Eigen::Vector2d(0, -r), c + Eigen::Vector2d(r, 0.8 * r),
                           c + Eigen::Vector2d(-r, 0.8 * r)},
                          s.color);
      break;
    case MarkerShape::kStar: {
      // Five points, drawn as five triangles from the centre (each convex).
      const double inner = 0.42 * r;
      for (int k = 0; k < 5; ++k) {
        const double a = -kPi / 2 + k * 2 * kPi / 5;
        const Eigen::Vector2d tip = c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        const Eigen::Vector2d left =
            c + inner * Eigen::Vector2d(std::cos(a - kPi / 5), std::sin(a - kPi / 5));
        const Eigen::Vector2d right =
            c + inner * Eigen::Vector2d(std::cos(a + kPi / 5), std::sin(a + kPi / 5));
        canvas.fill_polygon({c, left, tip, right}, s.color);
      }
      break;
    }
  }
}

}  // namespace detail

void draw_points(Axes& axes, const Eigen::Ref<const Eigen::MatrixXd>& points,
                 const MarkerStyle& style, const std::string& field) {
  require(points.rows() >= 1, field, ": needs at least one point, got none");
  require(points.cols() == 2, field, ": needs 2 columns (x, y), got ", points.cols());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    require(points.row(i).allFinite(), field, " row ", i, " is not finite: (", points(i, 0), ", ",
            points(i, 1), ")");
  }
  require(style.size_px > 0 && style.size_px <= 100, field, " marker size_px: needs (0, 100], got ",
          style.size_px);
  const Eigen::MatrixXd copy = points;
  const DataBox box{{copy.col(0).minCoeff(), copy.col(0).maxCoeff()},
                    {copy.col(1).minCoeff(), copy.col(1).maxCoeff()},
                    true};
  axes.add_layer(box, [copy, style](detail::Canvas& canvas, const Axes& ax) {
    for (Eigen::Index i = 0; i < copy.rows(); ++i) {
      detail::draw_marker(canvas, ax.to_pixel(copy(i, 0), copy(i, 1)), style);
    }
  });
  axes.add_legend_entry({style.legend_label, style.color, LegendGlyph::kMarker});
}

}  // namespace ilosa::viz
