#pragma once
// Line plots y(x), e.g. the end-effector speed against the position along the path (Fig. 5).
#include <optional>
#include <string>

#include <Eigen/Core>

#include "viz/figure.hpp"

namespace ilosa::viz {

struct LineStyle {
  std::optional<Rgb> color;  ///< empty: colors::cycle(number of lines already in the axes)
  double width_px = 2;
  bool dashed = false;
  std::string label;  ///< legend text (empty: no entry)
};

/// The polyline through (x(i), y(i)); x and y of equal size ≥ 2, finite (InvalidInput naming
/// `field` + ".x"/".y" otherwise).
void draw_line(Axes& axes, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>& y, const LineStyle& style = {},
               const std::string& field = "line");

/// A vertical or horizontal reference line across the plot area (e.g. the contact-loss point).
void draw_vertical_line(Axes& axes, double x, const LineStyle& style = {});
void draw_horizontal_line(Axes& axes, double y, const LineStyle& style = {});

}  // namespace ilosa::viz
