#pragma once
// Feedback interpretation (Sec. III-B, Eq. 5), per axis i, with the input scaled as u_i·Δ_lim:
//   if |Δx_i + u_iΔ_lim| > Δ_lim or K_i > K_mean:
//       ΔK_inc,i = K_i (|Δx_i + u_iΔ_lim| / Δ_lim − 1),  ΔΔx_i = 0     (stiffness, Eq. 5)
//   else
//       ΔΔx_i = u_iΔ_lim,  ΔK_inc,i = 0                                 (attractor distance)
// An axis with u_i = 0 gives no increment. ΔK_inc solves (K + ΔK_inc) Δ_lim = K |Δx + Δx_inc|.
#include <Eigen/Core>

namespace ilosa::learners {

struct FeedbackIncrements {
  Eigen::Vector3d attractor_distance_m = Eigen::Vector3d::Zero();  ///< ΔΔx (ε of the attractor GP)
  Eigen::Vector3d stiffness_n_per_m = Eigen::Vector3d::Zero();  ///< ΔK_inc (ε of the stiffness GP)
};

/// `attractor_distance_m` Δx and `stiffness_n_per_m` K are the clipped predictions at x;
/// `mean_stiffness_n_per_m` is the K_mean of the test K_i > K_mean (plus any round-off margin).
FeedbackIncrements interpret_feedback(const Eigen::Vector3d& input,
                                      const Eigen::Vector3d& attractor_distance_m,
                                      const Eigen::Vector3d& stiffness_n_per_m,
                                      double attractor_distance_limit_m,
                                      double mean_stiffness_n_per_m);

/// Whether some |u_i| exceeds the dead-band (the teacher is giving feedback).
bool is_feedback(const Eigen::Vector3d& input, double dead_band);

}  // namespace ilosa::learners
