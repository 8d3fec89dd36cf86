#pragma once
// Stiffness ellipses along a path: at each point the planar 2 × 2 block of the stiffness
// matrix K (N/m) is drawn as the ellipse whose semi-axes are K's eigenvectors with lengths
// eigenvalue × `metres_per_n_per_m`, so a stiffer direction is a longer axis.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "viz/figure.hpp"

namespace ilosa::viz {

struct StiffnessEllipseOptions {
  /// Data length of a semi-axis per N/m of stiffness; 0: chosen so the stiffest axis is
  /// 4 % of the larger data range.
  double metres_per_n_per_m = 0;
  int every = 1;  ///< draw every k-th point only
  Rgb color = colors::kRed;
  double line_width_px = 1.5;
  std::string legend_label;
  void validate() const;
};

/// centers: N × 2; stiffness: N symmetric positive semi-definite 2 × 2 matrices (N ≥ 1, finite).
void draw_stiffness_ellipses(Axes& axes, const Eigen::Ref<const Eigen::MatrixXd>& centers,
                             const std::vector<Eigen::Matrix2d>& stiffness,
                             const StiffnessEllipseOptions& options = {});

}  // namespace ilosa::viz
