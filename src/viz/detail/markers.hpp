#pragma once
// One marker at an image point (private to src/viz; used by markers.cpp and trajectories.cpp).
#include <Eigen/Core>

#include "viz/markers.hpp"

namespace ilosa::viz::detail {
class Canvas;
void draw_marker(Canvas& canvas, const Eigen::Vector2d& center_px, const MarkerStyle& style);
}  // namespace ilosa::viz::detail
