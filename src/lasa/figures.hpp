#pragma once
// The figures of a LASA run, drawn with ilosa::viz (docs/lasa.md):
//  * field.png: the learned field (arrows and streamlines) over the normalised variance
//    Σ(x)/Σ_max, the demonstrations (dashed) and the reproductions;
//  * convergence.png: the convergence map's starts, reached (green) or not (red), without and
//    with the stabilising prior, over the demonstrations.
// Plots are in the file's length unit (mm for LASA).
#include <string>

#include "lasa/shape_run.hpp"

namespace ilosa::lasa {

void write_field_figure(const ShapeRun& run, const std::string& path);
/// InvalidInput if the run has no convergence maps (convergence_grid 0).
void write_convergence_figure(const ShapeRun& run, const std::string& path);

}  // namespace ilosa::lasa
