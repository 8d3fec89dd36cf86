#pragma once
// Trajectories in a plane: several overlaid polylines with a legend, start and goal markers.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "viz/figure.hpp"

namespace ilosa::viz {

struct Trajectory {
  Eigen::MatrixXd points;    ///< N × 2 (data coordinates), N ≥ 2, finite
  std::string label;         ///< legend text (empty: no entry)
  std::optional<Rgb> color;  ///< empty: the i-th colour of colors::cycle
  bool dashed = false;
};

struct TrajectoryOptions {
  double line_width_px = 2;
  bool start_markers = true;  ///< a circle at each trajectory's first point
  bool goal_markers = true;   ///< a star at each trajectory's last point
  /// A shared goal drawn once instead of per-trajectory goal markers (e.g. the LASA origin).
  std::optional<Eigen::Vector2d> goal;
  void validate() const;
};

/// Draws the trajectories in order; InvalidInput naming "trajectories[i].points" for empty,
/// one-point or non-finite input.
void draw_trajectories(Axes& axes, const std::vector<Trajectory>& trajectories,
                       const TrajectoryOptions& options = {});

}  // namespace ilosa::viz
