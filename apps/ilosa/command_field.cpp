// `ilosa field`: a saved learner model's attractor-force field K_s Δx and its variance
// "furrow" on a plane through the workspace, as one PNG with two panels.
//   ilosa field --model MODEL.json --out FIELD.png [--plane z=0.3] [--range x0:x1,y0:y1]
//               [--arrows 21] [--samples 120] [--streamlines] [--stabilizer]
// The plane fixes one coordinate (default: z at the training data's mean); the range covers the
// other two in the order x, y, z without the fixed one (default: the data's box plus 25 %).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"
#include "ilosa/output_paths.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/model_file.hpp"
#include "report/learner_plane.hpp"
#include "viz/figure.hpp"
#include "viz/paper_figures.hpp"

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

void run_field(const FieldArgs& args) {
  require(args.arrows >= 2 && args.arrows <= 200, "--arrows: needs 2 … 200, got ", args.arrows);
  require(args.samples >= 2 && args.samples <= 1000, "--samples: needs 2 … 1000, got ",
          args.samples);
  require_distinct_files({{"--model", args.model}}, {{"--out", args.out}});
  require_writable_file({"--out", args.out});
  const auto learner = learners::load_model(args.model);
  const Eigen::MatrixXd X = learner->state().positions_m;
  require(X.rows() > 0, "--model '", args.model, "' has no training data");

  report::PlaneSection plane = report::parse_plane("z=0", "--plane");
  if (args.plane.empty()) {
    plane.value_m = X.col(2).mean();
  } else {
    plane = report::parse_plane(args.plane, "--plane");
  }
  report::PlaneWindow window = report::padded_window(plane, X);
  if (!args.range.empty()) {
    const char* names[] = {"x", "y", "z"};
    const std::string a0 = names[plane.axes[0]], a1 = names[plane.axes[1]];
    const auto comma = args.range.find(',');
    require(comma != std::string::npos, "--range: expected 'min:max,min:max' (", a0, " then ", a1,
            "), got '", args.range, "'");
    window.u = viz::parse_range(args.range.substr(0, comma), "--range " + a0);
    window.v = viz::parse_range(args.range.substr(comma + 1), "--range " + a1);
    for (const auto* range : {&window.u, &window.v}) {
      require(std::abs(range->min) <= report::kMaxWorkspaceCoordinate_m &&
                  std::abs(range->max) <= report::kMaxWorkspaceCoordinate_m,
              "--range: '", args.range,
              "' reaches outside the workspace (|value| <= ", report::kMaxWorkspaceCoordinate_m,
              " m)");
    }
  }
  report::PlaneSampling sampling;
  sampling.arrows = args.arrows;
  sampling.samples = args.samples;
  sampling.with_stabilizer = args.stabilizer;
  const report::LearnerPlaneFields fields =
      report::sample_learner_plane(*learner, plane, window, sampling);

  viz::FigureOptions fo;
  fo.width_px = 1400;
  fo.height_px = 620;
  fo.cols = 2;
  fo.title = "learner model " + args.model + " on the plane " + plane.describe();
  viz::Figure figure(fo);
  viz::FieldPanel force = report::field_panel(
      fields, args.stabilizer ? "attractor force K_s dx + f_stable" : "attractor force K_s dx");
  force.streamlines = args.streamlines;
  viz::draw_field_panel(figure.axes(0, 0), force);
  const double top = std::max(fields.prior_variance, fields.variance.values.maxCoeff());
  viz::draw_furrow_panel(figure.axes(0, 1),
                         report::furrow_panel(fields, "variance (furrow) of the attractor GP"),
                         {0, top});
  figure.save_png(args.out);

  const Eigen::ArrayXXd magnitude =
      (fields.force.u.array().square() + fields.force.v.array().square()).sqrt();
  std::cout << "field: " << args.out << "\n"
            << "plane: " << plane.describe() << "; " << plane.axis_label(0) << " " << window.u.min
            << ":" << window.u.max << ", " << plane.axis_label(1) << " " << window.v.min << ":"
            << window.v.max << "\n"
            << "largest force on the plane: " << magnitude.maxCoeff() << " N\n"
            << "variance on the plane: " << fields.variance.values.minCoeff() << " … "
            << fields.variance.values.maxCoeff() << " (prior " << fields.prior_variance << ")\n";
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
