#pragma once
// The reproduction metrics of the LASA benchmark (docs/lasa.md gives the definitions). Curves are
// T × 2 polylines, one sample per row, in whatever length unit the caller uses (the benchmark
// reports millimetres); every function is unit-agnostic.
#include <Eigen/Core>

namespace ilosa::lasa {

/// Dynamic time warping: the warping path from (0, 0) to (n−1, m−1) (steps (1,1), (1,0), (0,1))
/// minimising the summed Euclidean point distances; returns that sum divided by the path's
/// number of pairs, i.e. the mean distance between aligned points. Ties prefer the diagonal,
/// then a step in `a`, then a step in `b`. O(n m) time, O(m) memory.
double dtw_distance(const Eigen::Ref<const Eigen::MatrixXd>& a,
                    const Eigen::Ref<const Eigen::MatrixXd>& b);

/// `curve` linearly resampled to `samples` points uniform in its sample index (i.e. in time for
/// a uniformly sampled curve); a single point is repeated.
Eigen::MatrixXd resample_uniform(const Eigen::Ref<const Eigen::MatrixXd>& curve,
                                 Eigen::Index samples);

/// Swept error area: the reproduction resampled to the demonstration's sample count T, then
/// Σ_k area(x_k, x_k+1, r_k+1, r_k) over the T − 1 quadrilaterals, each as two triangles
/// (x_k, x_k+1, r_k+1) and (x_k, r_k+1, r_k). Unit: length².
double swept_error_area(const Eigen::Ref<const Eigen::MatrixXd>& reproduction,
                        const Eigen::Ref<const Eigen::MatrixXd>& demonstration);

/// Root mean square of the velocity error |f(x_k) − v_k| over the demonstration's samples,
/// given the learned field at the demonstration's positions (T × 2) and the recorded v (T × 2).
double velocity_rms_error(const Eigen::Ref<const Eigen::MatrixXd>& predicted,
                          const Eigen::Ref<const Eigen::MatrixXd>& recorded);

/// Distance from the reproduction's last point to the goal.
double end_error(const Eigen::Ref<const Eigen::MatrixXd>& reproduction,
                 const Eigen::Ref<const Eigen::VectorXd>& goal);

}  // namespace ilosa::lasa
