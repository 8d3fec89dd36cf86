#include "viz/paper_figures.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"
#include "viz/ellipses.hpp"
#include "viz/heat_map.hpp"
#include "viz/line_plot.hpp"
#include "viz/markers.hpp"
#include "viz/vector_field.hpp"

namespace ilosa::viz {
namespace {

double peak_magnitude(const GridVectorField& f) {
  return std::sqrt((f.u.array().square() + f.v.array().square()).maxCoeff());
}

std::unique_ptr<Figure> single_panel(const std::string& figure_title, const FieldPanel& panel) {
  FigureOptions fo;
  fo.width_px = 900;
  fo.height_px = 720;
  fo.title = figure_title;
  auto figure = std::make_unique<Figure>(fo);
  draw_field_panel(figure->axes(), panel);
  return figure;
}

void draw_obstacle(Axes& axes, const Eigen::MatrixXd& outline, const std::string& field) {
  require(outline.rows() >= 3 && outline.cols() == 2, field, ": needs at least 3 points × 2, got ",
          outline.rows(), " x ", outline.cols());
  require(outline.allFinite(), field, " is not finite");
  const DataBox box{{outline.col(0).minCoeff(), outline.col(0).maxCoeff()},
                    {outline.col(1).minCoeff(), outline.col(1).maxCoeff()},
                    true};
  axes.add_layer(box, [outline](detail::Canvas& canvas, const Axes& ax) {
    std::vector<Eigen::Vector2d> pixels;
    for (Eigen::Index i = 0; i < outline.rows(); ++i) {
      pixels.push_back(ax.to_pixel(outline(i, 0), outline(i, 1)));
    }
    canvas.fill_polygon(pixels, Rgb{190, 190, 190});
    pixels.push_back(pixels.front());
    canvas.polyline(pixels, colors::kBlack, 1.5);
  });
  axes.add_legend_entry({"obstacle", Rgb{190, 190, 190}, LegendGlyph::kMarker});
}

}  // namespace

void draw_field_panel(Axes& axes, const FieldPanel& panel,
                      const std::optional<Range>& magnitude_range) {
  const std::string name = "field panel '" + panel.title + "'";
  panel.force.validate(name + " force");
  axes.options().title = panel.title;
  axes.options().x_label = panel.x_label;
  axes.options().y_label = panel.y_label;
  axes.options().equal_aspect = true;
  // The plot shows the field's grid (half a cell beyond the outer arrows), whatever the
  // overlays' extent.
  const GridVectorField& f = panel.force;
  const double hx = 0.5 * (f.x(f.x.size() - 1) - f.x(0)) / static_cast<double>(f.x.size() - 1);
  const double hy = 0.5 * (f.y(f.y.size() - 1) - f.y(0)) / static_cast<double>(f.y.size() - 1);
  if (!axes.options().x_range)
    axes.options().x_range = Range{f.x(0) - hx, f.x(f.x.size() - 1) + hx};
  if (!axes.options().y_range)
    axes.options().y_range = Range{f.y(0) - hy, f.y(f.y.size() - 1) + hy};
  for (std::size_t i = 0; i < panel.obstacles.size(); ++i) {
    draw_obstacle(axes, panel.obstacles[i], name + " obstacles[" + std::to_string(i) + "]");
  }
  VectorFieldOptions vo;
  vo.streamlines = panel.streamlines;
  vo.streamline_color = Rgb{170, 170, 170};
  vo.colorbar_label = "|K_s dx| [N]";
  vo.magnitude_range = magnitude_range;
  vo.arrows_x = static_cast<int>(panel.force.x.size());
  vo.arrows_y = static_cast<int>(panel.force.y.size());
  draw_vector_field(axes, panel.force, vo);
  if (panel.training_points.size() > 0) {
    draw_points(axes, panel.training_points,
                {MarkerShape::kFilledCircle, colors::kBlack, 2, 1, "training data"},
                name + " training_points");
  }
  if (!panel.trajectories.empty()) {
    TrajectoryOptions to;
    to.goal = panel.goal;
    draw_trajectories(axes, panel.trajectories, to);
  } else if (panel.goal) {
    Eigen::MatrixXd g(1, 2);
    g << panel.goal->x(), panel.goal->y();
    draw_points(axes, g, {MarkerShape::kStar, colors::kBlack, 9, 1, "goal"}, name + " goal");
  }
  if (panel.ellipse_centers.size() > 0 || !panel.stiffness.empty()) {
    StiffnessEllipseOptions eo;
    eo.legend_label = "stiffness";
    draw_stiffness_ellipses(axes, panel.ellipse_centers, panel.stiffness, eo);
  }
}

void draw_furrow_panel(Axes& axes, const FurrowPanel& panel, const Range& variance_range) {
  const std::string name = "furrow panel '" + panel.title + "'";
  panel.variance.validate(name + " variance");
  axes.options().title = panel.title;
  axes.options().x_label = panel.x_label;
  axes.options().y_label = panel.y_label;
  axes.options().equal_aspect = true;
  HeatMapOptions ho;
  ho.scale.map = Colormap::kMagma;
  ho.value_range = variance_range;
  ho.colorbar_label = "variance [m^2]";
  draw_heat_map(axes, panel.variance, ho);
  draw_points(axes, panel.training_points,
              {MarkerShape::kFilledCircle, Rgb{0, 200, 255}, 3, 1, "training data"},
              name + " training_points");
}

std::unique_ptr<Figure> make_unplug_fields_figure(const FieldPanel& single_demonstration,
                                                  const FieldPanel& multiple_demonstrations) {
  single_demonstration.force.validate("Fig. 2 single-demonstration force");
  multiple_demonstrations.force.validate("Fig. 2 multiple-demonstration force");
  const double peak = std::max(peak_magnitude(single_demonstration.force),
                               peak_magnitude(multiple_demonstrations.force));
  const Range magnitudes{0, peak > 0 ? peak : 1};
  FigureOptions fo;
  fo.width_px = 1500;
  fo.height_px = 680;
  fo.cols = 2;
  fo.title = "Fig. 2  unplug: attractor force after one and after several demonstrations";
  auto figure = std::make_unique<Figure>(fo);
  draw_field_panel(figure->axes(0, 0), single_demonstration, magnitudes);
  draw_field_panel(figure->axes(0, 1), multiple_demonstrations, magnitudes);
  return figure;
}

std::unique_ptr<Figure> make_push_box_field_figure(const FieldPanel& panel) {
  return single_panel("Fig. 4  push box: attractor force and stiffness", panel);
}

std::unique_ptr<Figure> make_wiping_field_figure(const FieldPanel& panel) {
  return single_panel("Fig. 6  wiping: attractor force and stiffness", panel);
}

std::unique_ptr<Figure> make_obstacle_field_figure(const FieldPanel& panel) {
  require(!panel.trajectories.empty(),
          "Fig. 7 trajectories: needs the roll-outs after the correction, got none");
  return single_panel("Fig. 7  field and roll-outs after the obstacle correction", panel);
}

std::unique_ptr<Figure> make_contact_loss_speed_figure(const std::vector<SpeedProfile>& profiles,
                                                       double contact_loss_position_m) {
  require(!profiles.empty(), "Fig. 5 profiles: needs at least one speed profile, got none");
  require(std::isfinite(contact_loss_position_m),
          "Fig. 5 contact_loss_position_m is not finite: ", contact_loss_position_m);
  FigureOptions fo;
  fo.width_px = 900;
  fo.height_px = 560;
  fo.title = "Fig. 5  push box: speed at the loss of contact";
  auto figure = std::make_unique<Figure>(fo);
  Axes& ax = figure->axes();
  ax.options().x_label = "position along the path [m]";
  ax.options().y_label = "speed [m/s]";
  ax.options().legend = LegendPosition::kUpperLeft;
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    const auto& p = profiles[i];
    LineStyle style;
    style.label = p.label;
    draw_line(ax, p.position_m, p.speed_m_per_s, style,
              "Fig. 5 profiles[" + std::to_string(i) + "] ('" + p.label + "')");
  }
  draw_vertical_line(ax, contact_loss_position_m, {colors::kGrey, 1.5, true, "contact loss"});
  return figure;
}

std::unique_ptr<Figure> make_variance_furrows_figure(const FurrowPanel& one_demonstration,
                                                     const FurrowPanel& three_demonstrations) {
  one_demonstration.variance.validate("furrow (one demonstration) variance");
  three_demonstrations.variance.validate("furrow (three demonstrations) variance");
  double top = std::max(one_demonstration.variance.values.maxCoeff(),
                        three_demonstrations.variance.values.maxCoeff());
  for (const auto* p : {&one_demonstration, &three_demonstrations}) {
    if (p->prior_variance) {
      require(std::isfinite(*p->prior_variance) && *p->prior_variance > 0, "furrow panel '",
              p->title, "' prior_variance: needs > 0, got ", *p->prior_variance);
      top = std::max(top, *p->prior_variance);
    }
  }
  const Range range{0, top > 0 ? top : 1};
  FigureOptions fo;
  fo.width_px = 1500;
  fo.height_px = 680;
  fo.cols = 2;
  fo.title = "Variance furrow of the attractor GP after one and after three demonstrations";
  auto figure = std::make_unique<Figure>(fo);
  draw_furrow_panel(figure->axes(0, 0), one_demonstration, range);
  draw_furrow_panel(figure->axes(0, 1), three_demonstrations, range);
  return figure;
}

}  // namespace ilosa::viz
