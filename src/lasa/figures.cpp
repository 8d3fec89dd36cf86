#include "lasa/figures.hpp"

#include <cstdio>

#include "common/errors.hpp"
#include "viz/figure.hpp"
#include "viz/heat_map.hpp"
#include "viz/markers.hpp"
#include "viz/trajectories.hpp"
#include "viz/vector_field.hpp"

namespace ilosa::lasa {
namespace {

// The demonstrations' bounding box in the file's unit, widened by `margin` of its size.
std::pair<viz::Range, viz::Range> plot_box(const ShapeRun& run, double margin) {
  Eigen::Vector2d lower = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d upper = -lower;
  for (const auto& d : run.shape.demos) {
    lower = lower.cwiseMin(d.position.colwise().minCoeff().transpose());
    upper = upper.cwiseMax(d.position.colwise().maxCoeff().transpose());
  }
  lower /= run.shape.unit_m;
  upper /= run.shape.unit_m;
  const Eigen::Vector2d pad = margin * (upper - lower);
  return {viz::Range{lower.x() - pad.x(), upper.x() + pad.x()},
          viz::Range{lower.y() - pad.y(), upper.y() + pad.y()}};
}

std::vector<viz::Trajectory> demonstrations(const ShapeRun& run) {
  std::vector<viz::Trajectory> out;
  for (std::size_t i = 0; i < run.shape.demos.size(); ++i)
    out.push_back({run.shape.demos[i].position / run.shape.unit_m, i == 0 ? "demonstrations" : "",
                   viz::colors::kBlack, true});
  return out;
}

std::string unit_label(const ShapeRun& run, const char* axis) {
  const bool mm = run.shape.unit_m == 1e-3;
  return std::string(axis) + (mm ? " [mm]" : " [file unit]");
}

void label_axes(viz::Axes& ax, const ShapeRun& run, const std::string& title) {
  ax.options().title = title;
  ax.options().x_label = unit_label(run, "x");
  ax.options().y_label = unit_label(run, "y");
  ax.options().equal_aspect = true;
}

}  // namespace

void write_field_figure(const ShapeRun& run, const std::string& path) {
  const auto& system = run.learned->system;
  const double unit = run.shape.unit_m;
  const auto [xr, yr] = plot_box(run, run.config.convergence_margin);
  viz::Figure figure({900, 720, 1, 1, "", viz::colors::kWhite});
  viz::Axes& ax = figure.axes();
  label_axes(ax, run,
             run.shape.name + ": learned field over the variance, demonstrations, reproductions");
  ax.options().x_range = xr;
  ax.options().y_range = yr;
  ax.options().legend = viz::LegendPosition::kLowerRight;
  const double prior = system.prior_variance();
  viz::HeatMapOptions heat;
  heat.samples_x = heat.samples_y = 80;
  heat.value_range = viz::Range{0, 1};
  // ASCII only: the figure fonts have no Greek letters.
  heat.colorbar_label = "variance / prior variance";
  viz::draw_heat_map(
      ax, [&](double x, double y) { return system.variance(Eigen::Vector2d(x, y) * unit) / prior; },
      xr, yr, heat);
  viz::VectorFieldOptions arrows;
  arrows.streamlines = true;
  arrows.colorbar = false;
  arrows.streamline_color = viz::colors::kWhite;
  arrows.legend_label = "learned field";
  const FieldTerms terms = run.terms;
  viz::draw_vector_field(
      ax,
      [&](double x, double y) -> Eigen::Vector2d {
        return system.velocity(Eigen::Vector2d(x, y) * unit, terms) / unit;
      },
      xr, yr, arrows);
  auto trajectories = demonstrations(run);
  for (std::size_t i = 0; i < run.reproductions.size(); ++i)
    if (run.reproductions[i].positions.rows() >= 2)
      trajectories.push_back({run.reproductions[i].positions / unit, i == 0 ? "reproductions" : "",
                              viz::colors::kRed, false});
  viz::TrajectoryOptions options;
  options.goal = Eigen::Vector2d::Zero();
  options.goal_markers = false;
  viz::draw_trajectories(ax, trajectories, options);
  figure.save_png(path);
}

void write_convergence_figure(const ShapeRun& run, const std::string& path) {
  require(run.without_prior && run.with_prior,
          "lasa: no convergence map to draw (convergence_grid is 0)");
  const double unit = run.shape.unit_m;
  viz::Figure figure(
      {1300, 620, 1, 2, run.shape.name + ": starts that reach the goal", viz::colors::kWhite});
  for (int panel = 0; panel < 2; ++panel) {
    const ConvergenceMap& map = panel == 0 ? *run.without_prior : *run.with_prior;
    viz::Axes& ax = figure.axes(0, panel);
    char title[96];
    std::snprintf(title, sizeof title, "%s the stabilising prior: %.0f %% reach the goal",
                  panel == 0 ? "without" : "with", 100 * map.fraction());
    label_axes(ax, run, title);
    ax.options().x_range = viz::Range{map.lower.x() / unit, map.upper.x() / unit};
    ax.options().y_range = viz::Range{map.lower.y() / unit, map.upper.y() / unit};
    ax.options().legend = viz::LegendPosition::kLowerRight;
    viz::TrajectoryOptions options;
    options.start_markers = false;
    options.goal_markers = false;
    options.goal = Eigen::Vector2d::Zero();
    viz::draw_trajectories(ax, demonstrations(run), options);
    const Eigen::MatrixXd starts = map.starts() / unit;
    std::vector<Eigen::Index> hit, miss;
    for (Eigen::Index i = 0; i < starts.rows(); ++i)
      (map.reached[static_cast<std::size_t>(i)] ? hit : miss).push_back(i);
    if (!hit.empty())
      viz::draw_points(ax, starts(hit, Eigen::all),
                       {viz::MarkerShape::kFilledCircle, viz::colors::kGreen, 5, 1.5, "reached"});
    if (!miss.empty())
      viz::draw_points(ax, starts(miss, Eigen::all),
                       {viz::MarkerShape::kCross, viz::colors::kRed, 5, 2, "not reached"});
  }
  figure.save_png(path);
}

}  // namespace ilosa::lasa
