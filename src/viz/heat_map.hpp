#pragma once
// Scalar fields as heat maps with a colour bar (the variance "furrow" of the attractor GP).
// Training points go on top with draw_points (markers.hpp).
#include <optional>
#include <string>

#include "viz/figure.hpp"
#include "viz/grid_field.hpp"

namespace ilosa::viz {

struct HeatMapOptions {
  int samples_x = 160;  ///< callable form: grid resolution
  int samples_y = 160;
  ColorScale scale;                  ///< its min/max are ignored when `value_range` is empty
  std::optional<Range> value_range;  ///< empty: the sampled minimum … maximum
  bool colorbar = true;
  std::string colorbar_label = "variance";
  /// Bilinear smoothing between grid values (false: nearest cell, blocky).
  bool interpolate = true;
  void validate() const;
};

/// Samples f over the ranges and draws it as an image filling the data rectangle.
void draw_heat_map(Axes& axes, const PlaneScalarFunction& f, const Range& x, const Range& y,
                   HeatMapOptions options = {});
void draw_heat_map(Axes& axes, const GridScalarField& field, HeatMapOptions options = {});

}  // namespace ilosa::viz
