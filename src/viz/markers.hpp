#pragma once
// Point markers: training data on a heat map, start and goal of trajectories.
#include <string>

#include <Eigen/Core>

#include "viz/figure.hpp"

namespace ilosa::viz {

enum class MarkerShape { kCircle, kFilledCircle, kSquare, kCross, kStar, kTriangle };

struct MarkerStyle {
  MarkerShape shape = MarkerShape::kFilledCircle;
  Rgb color = colors::kBlack;
  double size_px = 5;  ///< radius (half-width)
  double line_width_px = 1.5;
  std::string legend_label;  ///< empty: no legend entry
};

/// One marker per row of `points` (N × 2, data coordinates; N ≥ 1, finite), InvalidInput
/// naming `field` otherwise.
void draw_points(Axes& axes, const Eigen::Ref<const Eigen::MatrixXd>& points,
                 const MarkerStyle& style = {}, const std::string& field = "points");

}  // namespace ilosa::viz
