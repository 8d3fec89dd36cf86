#pragma once
// Builders of the paper's figures (Franzese et al., IROS 2021) from plain arrays, so a report
// can render them from an experiment run's outputs without knowing how they were computed:
//
//   Fig. 2  unplug: attractor-force fields after a single and after multiple demonstrations
//   Fig. 4  push box: the field with the executed trajectory and stiffness ellipses
//   Fig. 5  push box: speed vs position along the path at contact loss, both variants
//   Fig. 6  wiping: the field with the wiping trajectory and stiffness ellipses
//   Fig. 7  the field with five overlapping trajectories after the obstacle correction
//   furrows the attractor GP's variance after one and after three demonstrations
//
//   FieldPanel single{"single demonstration", field_1, {{demo_xy, "demonstration"}}};
//   FieldPanel multiple{"three demonstrations", field_3, demos_xy};
//   make_unplug_fields_figure(single, multiple)->save_png("out/paper/fig2.png");
//
// Every builder validates its input (InvalidInput naming the panel and field) and returns the
// figure, which can be saved or inspected. docs/viz.md lists the inputs of each figure.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "viz/figure.hpp"
#include "viz/grid_field.hpp"
#include "viz/trajectories.hpp"

namespace ilosa::viz {

/// One field panel: the attractor force (N) sampled on a grid of a plane, and overlays.
struct FieldPanel {
  std::string title;
  GridVectorField force;                   ///< K_s Δx on the plane (N), see GridVectorField
  std::vector<Trajectory> trajectories;    ///< demonstrations or roll-outs (N × 2 each, m)
  Eigen::MatrixXd training_points;         ///< M × 2 (m), or empty
  Eigen::MatrixXd ellipse_centers;         ///< P × 2 (m), or empty
  std::vector<Eigen::Matrix2d> stiffness;  ///< P planar stiffness blocks (N/m)
  std::vector<Eigen::MatrixXd> obstacles;  ///< convex outlines, Q × 2 each (m), drawn filled
  std::optional<Eigen::Vector2d> goal;     ///< a shared goal marker (m)
  std::string x_label = "x [m]";
  std::string y_label = "y [m]";
  bool streamlines = true;
};

/// One variance panel: the attractor GP's variance on a grid, and its training inputs.
struct FurrowPanel {
  std::string title;
  GridScalarField variance;         ///< Σ(x) on the plane (m²)
  Eigen::MatrixXd training_points;  ///< M × 2 (m), M ≥ 1
  /// Σ_max, the prior variance: the colour scale is 0 … max(Σ_max, largest value) so that
  /// two panels with the same prior compare. Empty: 0 … the larger panel maximum.
  std::optional<double> prior_variance;
  std::string x_label = "x [m]";
  std::string y_label = "y [m]";
};

/// One speed profile of Fig. 5.
struct SpeedProfile {
  std::string label;              ///< e.g. "ILoSA (stiffness modulated)"
  Eigen::VectorXd position_m;     ///< position along the path, increasing or not
  Eigen::VectorXd speed_m_per_s;  ///< same size, ≥ 2 values
};

/// Fig. 2: two field panels side by side on one colour scale.
std::unique_ptr<Figure> make_unplug_fields_figure(const FieldPanel& single_demonstration,
                                                  const FieldPanel& multiple_demonstrations);
/// Fig. 4: one field panel (push box).
std::unique_ptr<Figure> make_push_box_field_figure(const FieldPanel& panel);
/// Fig. 5: speed profiles with the contact-loss position as a dashed vertical line.
std::unique_ptr<Figure> make_contact_loss_speed_figure(const std::vector<SpeedProfile>& profiles,
                                                       double contact_loss_position_m);
/// Fig. 6: one field panel (wiping).
std::unique_ptr<Figure> make_wiping_field_figure(const FieldPanel& panel);
/// Fig. 7: one field panel with its trajectories (five in the paper) and the obstacle.
std::unique_ptr<Figure> make_obstacle_field_figure(const FieldPanel& panel);
/// The variance furrows after one and after three demonstrations, on one colour scale.
std::unique_ptr<Figure> make_variance_furrows_figure(const FurrowPanel& one_demonstration,
                                                     const FurrowPanel& three_demonstrations);

/// The building block of the field figures: draws `panel` into `axes` with magnitudes
/// coloured over `magnitude_range` (empty: the panel's own 0 … maximum).
void draw_field_panel(Axes& axes, const FieldPanel& panel,
                      const std::optional<Range>& magnitude_range = std::nullopt);
/// The building block of the furrow figure.
void draw_furrow_panel(Axes& axes, const FurrowPanel& panel, const Range& variance_range);

}  // namespace ilosa::viz
