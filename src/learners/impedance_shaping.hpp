#pragma once
// Force to impedance and uncertainty modulation (Sec. III-D, §8 of the algorithm page).
//
// Per axis, f = K Δx + f_stable. Symmetric split (default): if |f| > K Δ_lim then
// Δx = sign(f) Δ_lim and K = |f| / Δ_lim, else Δx ← Δx + f_stable / K. One-sided split (the
// public code): the same test on f > K Δ_lim only. Either way the new K Δx equals f, so the
// spring force the robot feels is f; the symmetric split also keeps |Δx| ≤ Δ_lim.
//
// Eq. 7: where r = Σ/Σ_max > θ_K, K ← K (1 − r)/(1 − θ_K); the same factor scales the
// rotational stiffness. Returned as a factor so callers scale what they need.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/registry.hpp"

namespace ilosa::learners {

enum class ForceSplit { kSymmetric, kOneSided };

/// "symmetric" or "one-sided"; anything else is an InvalidInput error.
using ForceSplitRegistry = Registry<ForceSplit()>;
ForceSplitRegistry& force_split_registry();
/// An unknown name is an InvalidInput error listing the known ones.
ForceSplit force_split_from_string(const std::string& name);
std::vector<std::string> force_split_names();

/// Spreads f = K Δx + f_stable into `attractor_distance_m` and `stiffness_n_per_m` in place.
void split_force(ForceSplit split, const Eigen::Vector3d& stabilizing_force_n,
                 double attractor_distance_limit_m, Eigen::Vector3d& attractor_distance_m,
                 Eigen::Vector3d& stiffness_n_per_m);

/// The Eq. 7 factor: 1 where variance/prior_variance ≤ threshold, else (1 − r)/(1 − threshold),
/// never below 0. A threshold of 0 makes the factor 1 − r everywhere.
double uncertainty_stiffness_factor(double variance, double prior_variance, double threshold);

}  // namespace ilosa::learners
