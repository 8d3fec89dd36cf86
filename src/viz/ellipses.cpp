#include "viz/ellipses.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "viz/detail/canvas.hpp"

namespace ilosa::viz {

void StiffnessEllipseOptions::validate() const {
  require(std::isfinite(metres_per_n_per_m) && metres_per_n_per_m >= 0,
          "stiffness ellipse metres_per_n_per_m: needs >= 0, got ", metres_per_n_per_m);
  require(every >= 1, "stiffness ellipse every: needs >= 1, got ", every);
  require(line_width_px > 0 && line_width_px <= 20,
          "stiffness ellipse line_width_px: needs (0, 20], got ", line_width_px);
}

void draw_stiffness_ellipses(Axes& axes, const Eigen::Ref<const Eigen::MatrixXd>& centers,
                             const std::vector<Eigen::Matrix2d>& stiffness,
                             const StiffnessEllipseOptions& options) {
  options.validate();
  require(centers.rows() >= 1, "stiffness ellipse centers: needs at least one, got none");
  require(centers.cols() == 2, "stiffness ellipse centers: needs 2 columns, got ", centers.cols());
  require(static_cast<Eigen::Index>(stiffness.size()) == centers.rows(),
          "stiffness ellipse stiffness: needs one matrix per centre (", centers.rows(), "), got ",
          stiffness.size());
  struct Ellipse {
    Eigen::Vector2d center;
    Eigen::Vector2d eigenvalues;  // N/m, ascending
    Eigen::Matrix2d axes;         // columns: unit eigenvectors (data)
  };
  std::vector<Ellipse> ellipses;
  double stiffest = 0;
  for (Eigen::Index i = 0; i < centers.rows(); ++i) {
    const Eigen::Matrix2d& K = stiffness[static_cast<std::size_t>(i)];
    require(centers.row(i).allFinite(), "stiffness ellipse centers row ", i, " is not finite");
    require(K.allFinite(), "stiffness ellipse stiffness[", i, "] is not finite");
    require(std::abs(K(0, 1) - K(1, 0)) <= 1e-9 * (1 + K.norm()), "stiffness ellipse stiffness[", i,
            "] is not symmetric: ", K(0, 1), " vs ", K(1, 0));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(K);
    require(eig.eigenvalues()(0) >= -1e-9 * (1 + K.norm()), "stiffness ellipse stiffness[", i,
            "] has a negative eigenvalue ", eig.eigenvalues()(0));
    if (i % options.every != 0) continue;
    ellipses.push_back(
        {centers.row(i).transpose(), eig.eigenvalues().cwiseMax(0), eig.eigenvectors()});
    stiffest = std::max(stiffest, eig.eigenvalues()(1));
  }
  const Eigen::MatrixXd c = centers;
  DataBox box{
      {c.col(0).minCoeff(), c.col(0).maxCoeff()}, {c.col(1).minCoeff(), c.col(1).maxCoeff()}, true};
  double scale = options.metres_per_n_per_m;
  if (scale == 0) {
    const double extent = std::max({box.x.span(), box.y.span(), 1e-3});
    scale = stiffest > 0 ? 0.04 * extent / stiffest : 0;
  }
  // The ellipses reach out of the centres' box by the longest semi-axis.
  const double reach = scale * stiffest;
  box.x = {box.x.min - reach, box.x.max + reach};
  box.y = {box.y.min - reach, box.y.max + reach};
  axes.add_layer(box, [ellipses, scale, options](detail::Canvas& canvas, const Axes& ax) {
    for (const auto& e : ellipses) {
      // Map the data ellipse to pixels: its axes stay axes only with equal scales, so the
      // outline is drawn as a polygon through mapped points.
      std::vector<Eigen::Vector2d> outline;
      constexpr int kSegments = 48;
      for (int k = 0; k <= kSegments; ++k) {
        const double a = 2 * kPi * k / kSegments;
        const Eigen::Vector2d p =
            e.center + scale * (e.eigenvalues(0) * std::cos(a) * e.axes.col(0) +
                                e.eigenvalues(1) * std::sin(a) * e.axes.col(1));
        outline.push_back(ax.to_pixel(p.x(), p.y()));
      }
      canvas.polyline(outline, options.color, options.line_width_px);
    }
  });
  axes.add_legend_entry({options.legend_label, options.color, LegendGlyph::kLine});
}

}  // namespace ilosa::viz
