#include "viz/trajectories.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"
#include "viz/detail/markers.hpp"

namespace ilosa::viz {

void TrajectoryOptions::validate() const {
  require(line_width_px > 0 && line_width_px <= 20, "trajectory line_width_px: needs (0, 20], got ",
          line_width_px);
  if (goal) {
    require(goal->allFinite(), "trajectory goal is not finite: (", goal->x(), ", ", goal->y(), ")");
  }
}

void draw_trajectories(Axes& axes, const std::vector<Trajectory>& trajectories,
                       const TrajectoryOptions& options) {
  options.validate();
  require(!trajectories.empty(), "trajectories: needs at least one, got none");
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    const auto& p = trajectories[k].points;
    const std::string field = "trajectories[" + std::to_string(k) + "].points";
    require(p.cols() == 2, field, ": needs 2 columns (x, y), got ", p.cols());
    require(p.rows() >= 2, field, ": needs at least 2 points, got ", p.rows());
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      require(p.row(i).allFinite(), field, " row ", i, " is not finite: (", p(i, 0), ", ", p(i, 1),
              ")");
    }
  }
  for (const auto& t : trajectories) {
    const Rgb color = t.color ? *t.color : colors::cycle(axes.take_cycle_index());
    const Eigen::MatrixXd points = t.points;
    const DataBox box{{points.col(0).minCoeff(), points.col(0).maxCoeff()},
                      {points.col(1).minCoeff(), points.col(1).maxCoeff()},
                      true};
    const bool dashed = t.dashed;
    axes.add_layer(box, [points, color, dashed, options](detail::Canvas& canvas, const Axes& ax) {
      std::vector<Eigen::Vector2d> pixels;
      pixels.reserve(static_cast<std::size_t>(points.rows()));
      for (Eigen::Index i = 0; i < points.rows(); ++i) {
        pixels.push_back(ax.to_pixel(points(i, 0), points(i, 1)));
      }
      canvas.polyline(pixels, color, options.line_width_px, dashed);
      if (options.start_markers) {
        detail::draw_marker(canvas, pixels.front(), {MarkerShape::kCircle, color, 5, 2, ""});
      }
      if (options.goal_markers && !options.goal) {
        detail::draw_marker(canvas, pixels.back(), {MarkerShape::kStar, color, 8, 1, ""});
      }
    });
    axes.add_legend_entry(
        {t.label, color, t.dashed ? LegendGlyph::kDashedLine : LegendGlyph::kLine});
  }
  if (options.goal) {
    const Eigen::Vector2d goal = *options.goal;
    axes.add_layer(DataBox{{goal.x(), goal.x()}, {goal.y(), goal.y()}, true},
                   [goal](detail::Canvas& canvas, const Axes& ax) {
                     detail::draw_marker(canvas, ax.to_pixel(goal.x(), goal.y()),
                                         {MarkerShape::kStar, colors::kBlack, 9, 1, ""});
                   });
  }
}

}  // namespace ilosa::viz
