#include "report/learner_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "common/errors.hpp"

namespace ilosa::report {
namespace {

constexpr const char* kAxisNames[] = {"x", "y", "z"};

PlaneSection plane_fixing(int fixed_axis, double value_m) {
  PlaneSection plane;
  plane.fixed_axis = fixed_axis;
  plane.value_m = value_m;
  int k = 0;
  for (int a = 0; a < 3; ++a) {
    if (a != fixed_axis) plane.axes[static_cast<std::size_t>(k++)] = a;
  }
  return plane;
}

}  // namespace

std::string PlaneSection::describe() const {
  char text[64];
  std::snprintf(text, sizeof text, "%s = %.3f m", kAxisNames[fixed_axis], value_m);
  return text;
}

std::string PlaneSection::axis_label(int i) const {
  return std::string(kAxisNames[axes[static_cast<std::size_t>(i)]]) + " [m]";
}

Eigen::MatrixXd PlaneSection::project(const Eigen::MatrixXd& points) const {
  require(points.cols() == 3, "project: points need 3 columns, got ", points.cols());
  Eigen::MatrixXd out(points.rows(), 2);
  out.col(0) = points.col(axes[0]);
  out.col(1) = points.col(axes[1]);
  return out;
}

PlaneSection parse_plane(const std::string& text, const std::string& field) {
  const auto eq = text.find('=');
  require(eq == 1 && text.size() > 2 && (text[0] == 'x' || text[0] == 'y' || text[0] == 'z'), field,
          ": expected x=VALUE, y=VALUE or z=VALUE (metres), got '", text, "'");
  const std::string number = text.substr(2);
  char* end = nullptr;
  const double value = std::strtod(number.c_str(), &end);
  require(end == number.c_str() + number.size() && std::isfinite(value), field, ": '", number,
          "' is not a finite number in '", text, "'");
  require(std::abs(value) <= kMaxWorkspaceCoordinate_m, field, ": ", value,
          " m is outside the workspace (|value| <= ", kMaxWorkspaceCoordinate_m, " m) in '", text,
          "'");
  return plane_fixing(text[0] - 'x', value);
}

PlaneSection plane_of_least_spread(const Eigen::MatrixXd& points) {
  require(points.rows() > 0 && points.cols() == 3 && points.allFinite(),
          "plane_of_least_spread: needs finite N x 3 points, got ", points.rows(), " x ",
          points.cols());
  const Eigen::RowVector3d mean = points.colwise().mean();
  const Eigen::RowVector3d spread = (points.rowwise() - mean).cwiseAbs2().colwise().sum();
  Eigen::Index fixed = 0;
  spread.minCoeff(&fixed);
  return plane_fixing(static_cast<int>(fixed), mean(fixed));
}

PlaneSection plane_through_median(const Eigen::MatrixXd& points, int fixed_axis) {
  require(points.rows() > 0 && points.cols() == 3 && points.allFinite(),
          "plane_through_median: needs finite N x 3 points, got ", points.rows(), " x ",
          points.cols());
  require(fixed_axis >= 0 && fixed_axis < 3, "plane_through_median: axis must be 0, 1 or 2, got ",
          fixed_axis);
  std::vector<double> values(points.col(fixed_axis).data(),
                             points.col(fixed_axis).data() + points.rows());
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return plane_fixing(fixed_axis, *middle);
}

PlaneWindow padded_window(const PlaneSection& plane, const Eigen::MatrixXd& points, double fraction,
                          double min_pad_m) {
  require(points.rows() > 0 && points.cols() == 3, "padded_window: needs N x 3 points");
  const auto padded = [&](int axis) {
    const double lo = points.col(axis).minCoeff(), hi = points.col(axis).maxCoeff();
    const double pad = std::max(fraction * (hi - lo), min_pad_m);
    return viz::Range{lo - pad, hi + pad};
  };
  return {padded(plane.axes[0]), padded(plane.axes[1])};
}

void PlaneSampling::validate() const {
  require(arrows >= 2 && arrows <= 200, "arrows: needs 2 … 200, got ", arrows);
  require(samples >= 2 && samples <= 1000, "samples: needs 2 … 1000, got ", samples);
}

LearnerPlaneFields sample_learner_plane(learners::IlosaLearner& learner, const PlaneSection& plane,
                                        const PlaneWindow& window, const PlaneSampling& sampling) {
  sampling.validate();
  window.u.validate("window.u");
  window.v.validate("window.v");
  const learners::LearnerState state = learner.state();
  auto command = learner.make_command();
  const Eigen::Vector4d orientation = learner.sample_orientation(0);
  const auto at = [&](double u, double v) -> const learners::Command& {
    Eigen::Vector3d x;
    x(plane.fixed_axis) = plane.value_m;
    x(plane.axes[0]) = u;
    x(plane.axes[1]) = v;
    learner.command(x, orientation, command);
    return command;
  };
  const auto force = [&](double u, double v) {
    const auto& c = at(u, v);
    // K_s Δx with the diagonal stiffness sent to the controller (optionally plus f_stable).
    Eigen::Vector3d f = c.stiffness_n_per_m.cwiseProduct(c.attractor_distance_m);
    if (sampling.with_stabilizer) f += c.stabilizing_force_n;
    return Eigen::Vector2d(f(plane.axes[0]), f(plane.axes[1]));
  };
  const auto variance = [&](double u, double v) { return at(u, v).variance; };

  LearnerPlaneFields out;
  out.plane = plane;
  out.window = window;
  // Arrows at the centres of an arrows × arrows tiling of the window.
  const double du = 0.5 * window.u.span() / sampling.arrows;
  const double dv = 0.5 * window.v.span() / sampling.arrows;
  out.force = viz::sample_vector_field(force, {window.u.min + du, window.u.max - du},
                                       {window.v.min + dv, window.v.max - dv}, sampling.arrows,
                                       sampling.arrows, "attractor force");
  out.variance = viz::sample_scalar_field(variance, window.u, window.v, sampling.samples,
                                          sampling.samples, "variance");
  out.prior_variance = command.prior_variance;
  out.data = plane.project(state.positions_m);
  return out;
}

viz::FieldPanel field_panel(const LearnerPlaneFields& fields, const std::string& title) {
  viz::FieldPanel panel;
  panel.title = title;
  panel.force = fields.force;
  panel.training_points = fields.data;
  panel.x_label = fields.plane.axis_label(0);
  panel.y_label = fields.plane.axis_label(1);
  return panel;
}

viz::FurrowPanel furrow_panel(const LearnerPlaneFields& fields, const std::string& title) {
  viz::FurrowPanel panel;
  panel.title = title;
  panel.variance = fields.variance;
  panel.training_points = fields.data;
  panel.prior_variance = fields.prior_variance;
  panel.x_label = fields.plane.axis_label(0);
  panel.y_label = fields.plane.axis_label(1);
  return panel;
}

}  // namespace ilosa::report
