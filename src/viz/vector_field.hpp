#pragma once
// Vector fields as arrows on a grid, scaled and coloured by magnitude, with optional
// streamlines (the attractor force K_s Δx of the paper's Figs. 2, 4, 6, 7).
#include <string>

#include "viz/figure.hpp"
#include "viz/grid_field.hpp"

namespace ilosa::viz {

struct VectorFieldOptions {
  int arrows_x = 21;  ///< arrows along x (callable form; the grid form draws its own grid)
  int arrows_y = 21;  ///< arrows along y
  /// The longest arrow spans this fraction of one grid cell; others scale linearly with their
  /// magnitude, so lengths can be compared within one figure.
  double max_arrow_cell_fraction = 0.9;
  double line_width_px = 1.5;
  Colormap colormap = Colormap::kViridis;
  /// Colour range; empty: 0 … the largest magnitude.
  std::optional<Range> magnitude_range;
  bool colorbar = true;
  std::string colorbar_label = "|f| [N]";
  /// Streamlines traced through the bilinearly interpolated field (RK2, forward and back).
  bool streamlines = false;
  int streamline_seeds_per_axis = 8;  ///< seeds on a regular grid
  Rgb streamline_color = colors::kGrey;
  std::string legend_label;  ///< empty: no legend entry
  /// Checks every field; InvalidInput naming it.
  void validate() const;
};

/// Samples f on the arrow grid over the ranges (also sets the axes' ranges if unset) and draws.
void draw_vector_field(Axes& axes, const PlaneVectorFunction& f, const Range& x, const Range& y,
                       const VectorFieldOptions& options = {});
/// Draws one arrow per grid node of `field`.
void draw_vector_field(Axes& axes, const GridVectorField& field,
                       const VectorFieldOptions& options = {});

}  // namespace ilosa::viz
