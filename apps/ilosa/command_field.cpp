// `ilosa field`: a saved learner model's attractor-force field K_s Δx and its variance
// "furrow" on a plane through the workspace, as one PNG with two panels.
//   ilosa field --model MODEL.json --out FIELD.png [--plane z=0.3] [--range x0:x1,y0:y1]
//               [--arrows 21] [--samples 120] [--streamlines] [--stabilizer]
// The plane fixes one coordinate (default: z at the training data's mean); the range covers the
// other two in the order x, y, z without the fixed one (default: the data's box plus 25 %).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/model_file.hpp"
#include "viz/figure.hpp"
#include "viz/heat_map.hpp"
#include "viz/markers.hpp"
#include "viz/vector_field.hpp"

namespace ilosa::app {
namespace {

struct FieldArgs {
  std::string model;
  std::string out;
  std::string plane;
  std::string range;
  int arrows = 21;
  int samples = 120;
  bool streamlines = false;
  bool stabilizer = false;
};

struct Plane {
  int fixed_axis = 2;             // 0, 1, 2 = x, y, z
  std::array<int, 2> axes{0, 1};  // the plotted coordinates
  double value_m = 0;
};

constexpr const char* kAxisNames[] = {"x", "y", "z"};

Plane parse_plane(const std::string& text) {
  const auto eq = text.find('=');
  require(eq == 1 && text.size() > 2 && (text[0] == 'x' || text[0] == 'y' || text[0] == 'z'),
          "--plane: expected x=VALUE, y=VALUE or z=VALUE (metres), got '", text, "'");
  Plane plane;
  plane.fixed_axis = text[0] - 'x';
  const std::string number = text.substr(2);
  char* end = nullptr;
  plane.value_m = std::strtod(number.c_str(), &end);
  require(end == number.c_str() + number.size() && std::isfinite(plane.value_m), "--plane: '",
          number, "' is not a finite number in '", text, "'");
  int k = 0;
  for (int a = 0; a < 3; ++a) {
    if (a != plane.fixed_axis) plane.axes[static_cast<std::size_t>(k++)] = a;
  }
  return plane;
}

void run_field(const FieldArgs& args) {
  require(args.arrows >= 2 && args.arrows <= 200, "--arrows: needs 2 … 200, got ", args.arrows);
  require(args.samples >= 2 && args.samples <= 1000, "--samples: needs 2 … 1000, got ",
          args.samples);
  const auto learner = learners::load_model(args.model);
  const learners::LearnerState state = learner->state();
  const Eigen::MatrixXd& X = state.positions_m;
  require(X.rows() > 0, "--model '", args.model, "' has no training data");

  Plane plane;
  if (args.plane.empty()) {
    plane.value_m = X.col(2).mean();
  } else {
    plane = parse_plane(args.plane);
  }
  const int a0 = plane.axes[0], a1 = plane.axes[1];
  viz::Range r0, r1;
  if (args.range.empty()) {
    const auto padded = [&](int axis) {
      const double lo = X.col(axis).minCoeff(), hi = X.col(axis).maxCoeff();
      const double pad = std::max(0.25 * (hi - lo), 0.05);
      return viz::Range{lo - pad, hi + pad};
    };
    r0 = padded(a0);
    r1 = padded(a1);
  } else {
    const auto comma = args.range.find(',');
    require(comma != std::string::npos, "--range: expected 'min:max,min:max' (", kAxisNames[a0],
            " then ", kAxisNames[a1], "), got '", args.range, "'");
    r0 = viz::parse_range(args.range.substr(0, comma), std::string("--range ") + kAxisNames[a0]);
    r1 = viz::parse_range(args.range.substr(comma + 1), std::string("--range ") + kAxisNames[a1]);
  }

  // The learner's command at a point of the plane (orientation: the first sample's).
  auto command = learner->make_command();
  const Eigen::Vector4d orientation = learner->sample_orientation(0);
  const auto at = [&](double u, double v) -> const learners::Command& {
    Eigen::Vector3d x;
    x(plane.fixed_axis) = plane.value_m;
    x(a0) = u;
    x(a1) = v;
    learner->command(x, orientation, command);
    return command;
  };
  const auto force = [&](double u, double v) {
    const auto& c = at(u, v);
    // K_s Δx with the diagonal stiffness sent to the controller (optionally plus f_stable).
    Eigen::Vector3d f = c.stiffness_n_per_m.cwiseProduct(c.attractor_distance_m);
    if (args.stabilizer) f += c.stabilizing_force_n;
    return Eigen::Vector2d(f(a0), f(a1));
  };
  const auto variance = [&](double u, double v) { return at(u, v).variance; };

  viz::FigureOptions fo;
  fo.width_px = 1400;
  fo.height_px = 620;
  fo.cols = 2;
  char plane_text[64];
  std::snprintf(plane_text, sizeof plane_text, "%s = %.3f m", kAxisNames[plane.fixed_axis],
                plane.value_m);
  fo.title = "learner model " + args.model + " on the plane " + plane_text;
  viz::Figure figure(fo);
  const std::string xl = std::string(kAxisNames[a0]) + " [m]";
  const std::string yl = std::string(kAxisNames[a1]) + " [m]";

  viz::Axes& left = figure.axes(0, 0);
  left.options().title =
      args.stabilizer ? "attractor force K_s dx + f_stable" : "attractor force K_s dx";
  left.options().x_label = xl;
  left.options().y_label = yl;
  left.options().equal_aspect = true;
  viz::VectorFieldOptions vo;
  vo.arrows_x = vo.arrows_y = args.arrows;
  vo.streamlines = args.streamlines;
  const viz::GridVectorField field = viz::sample_vector_field(
      force, {r0.min + 0.5 * r0.span() / args.arrows, r0.max - 0.5 * r0.span() / args.arrows},
      {r1.min + 0.5 * r1.span() / args.arrows, r1.max - 0.5 * r1.span() / args.arrows}, args.arrows,
      args.arrows, "attractor force");
  left.options().x_range = r0;
  left.options().y_range = r1;
  viz::draw_vector_field(left, field, vo);

  viz::Axes& right = figure.axes(0, 1);
  right.options().title = "variance (furrow) of the attractor GP";
  right.options().x_label = xl;
  right.options().y_label = yl;
  right.options().equal_aspect = true;
  right.options().x_range = r0;
  right.options().y_range = r1;
  viz::HeatMapOptions ho;
  ho.samples_x = ho.samples_y = args.samples;
  ho.scale.map = viz::Colormap::kMagma;
  ho.colorbar_label = "variance [m^2]";
  const viz::GridScalarField furrow =
      viz::sample_scalar_field(variance, r0, r1, args.samples, args.samples, "variance");
  ho.value_range = viz::Range{0, std::max(command.prior_variance, furrow.values.maxCoeff())};
  viz::draw_heat_map(right, furrow, ho);
  Eigen::MatrixXd projected(X.rows(), 2);
  projected.col(0) = X.col(a0);
  projected.col(1) = X.col(a1);
  viz::draw_points(
      right, projected,
      {viz::MarkerShape::kFilledCircle, viz::Rgb{0, 200, 255}, 3, 1, "training data (projected)"},
      "training positions");
  viz::draw_points(left, projected, {viz::MarkerShape::kFilledCircle, viz::colors::kRed, 2, 1, ""},
                   "training positions");

  figure.save_png(args.out);
  const Eigen::ArrayXXd magnitude = (field.u.array().square() + field.v.array().square()).sqrt();
  std::cout << "field: " << args.out << "\n"
            << "plane: " << plane_text << "; " << kAxisNames[a0] << " " << r0.min << ":" << r0.max
            << " m, " << kAxisNames[a1] << " " << r1.min << ":" << r1.max << " m\n"
            << "largest force on the plane: " << magnitude.maxCoeff() << " N\n"
            << "variance on the plane: " << furrow.values.minCoeff() << " … "
            << furrow.values.maxCoeff() << " (prior " << command.prior_variance << ")\n";
}

void add_field(CLI::App& app) {
  auto args = std::make_shared<FieldArgs>();
  auto* cmd = app.add_subcommand(
      "field", "Render a learner model's attractor-force field and variance furrow (PNG)");
  cmd->add_option("--model", args->model, "learner model (from ilosa train)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "PNG to write")->required();
  cmd->add_option("--plane", args->plane,
                  "fixed coordinate, e.g. z=0.3 (m; default z at the data's mean)");
  cmd->add_option("--range", args->range,
                  "min:max,min:max of the two plotted coordinates (m; default: data box + 25 %)");
  cmd->add_option("--arrows", args->arrows, "arrows per axis")->capture_default_str();
  cmd->add_option("--samples", args->samples, "variance samples per axis")->capture_default_str();
  cmd->add_flag("--streamlines", args->streamlines, "draw streamlines of the force field");
  cmd->add_flag("--stabilizer", args->stabilizer, "add the stabilising force f_stable (Eq. 6)");
  cmd->callback([args] { run_field(*args); });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_field);

}  // namespace ilosa::app
