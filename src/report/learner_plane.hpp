#pragma once
// A trained learner seen on a plane through the workspace: the attractor force K_s Δx that the
// controller would apply (the fields of the paper's Figs. 2, 4, 6, 7) and the attractor GP's
// variance (the "furrow"), sampled on grids for the renderers of src/viz. Used by `ilosa field`
// and by the paper report.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learners/ilosa_learner.hpp"
#include "viz/figure.hpp"
#include "viz/grid_field.hpp"
#include "viz/paper_figures.hpp"

namespace ilosa::report {

/// The plane {x : x[fixed_axis] = value_m}; `axes` are the two plotted coordinates, in order.
struct PlaneSection {
  int fixed_axis = 2;  ///< 0, 1, 2 = x, y, z
  std::array<int, 2> axes{0, 1};
  double value_m = 0;
  /// "z = 0.300 m".
  std::string describe() const;
  /// "x [m]" for the plotted axis i (0 or 1).
  std::string axis_label(int i) const;
  /// The 2-D coordinates of 3-D points (N × 3 → N × 2).
  Eigen::MatrixXd project(const Eigen::MatrixXd& points) const;
};

/// How far from the robot's base a plane or a window of the workspace may lie (m): the Panda
/// reaches 0.855 m, so a coordinate beyond this is a slip (a missing decimal point, 1e308).
inline constexpr double kMaxWorkspaceCoordinate_m = 10.0;

/// "x=VALUE", "y=VALUE" or "z=VALUE" (metres, |VALUE| <= kMaxWorkspaceCoordinate_m);
/// InvalidInput naming `field` and the text.
PlaneSection parse_plane(const std::string& text, const std::string& field);
/// The plane through the mean of `points` (N × 3, N ≥ 1) normal to their axis of least spread.
PlaneSection plane_of_least_spread(const Eigen::MatrixXd& points);
/// The plane normal to `fixed_axis` (0, 1, 2) through the median of `points` along it, e.g. the
/// board of a wiping task, where the samples in contact outnumber those of the approach.
PlaneSection plane_through_median(const Eigen::MatrixXd& points, int fixed_axis);

/// The plotted window: the points' box on the plane plus `fraction` of its size (at least
/// `min_pad_m`) on every side.
struct PlaneWindow {
  viz::Range u, v;
};
PlaneWindow padded_window(const PlaneSection& plane, const Eigen::MatrixXd& points,
                          double fraction = 0.25, double min_pad_m = 0.05);

struct LearnerPlaneFields {
  PlaneSection plane;
  PlaneWindow window;
  viz::GridVectorField force;     ///< K_s Δx (+ f_stable if asked), N, on the arrow grid
  viz::GridScalarField variance;  ///< noisy variance Σ(x) of the attractor GP
  double prior_variance = 0;      ///< Σ_max
  Eigen::MatrixXd data;           ///< the training positions projected on the plane (N × 2)
};

struct PlaneSampling {
  int arrows = 21;               ///< per axis, 2 … 200
  int samples = 120;             ///< variance grid per axis, 2 … 1000
  bool with_stabilizer = false;  ///< add f_stable to K_s Δx
  void validate() const;
};

/// Commands the learner at every grid point (with the orientation of its first sample).
LearnerPlaneFields sample_learner_plane(learners::IlosaLearner& learner, const PlaneSection& plane,
                                        const PlaneWindow& window,
                                        const PlaneSampling& sampling = {});

/// The fields as the panels of src/viz/paper_figures.hpp (axis labels from the plane, the
/// training data projected on it), ready for overlays.
viz::FieldPanel field_panel(const LearnerPlaneFields& fields, const std::string& title);
viz::FurrowPanel furrow_panel(const LearnerPlaneFields& fields, const std::string& title);

}  // namespace ilosa::report
