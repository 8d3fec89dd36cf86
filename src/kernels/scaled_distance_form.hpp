#pragma once
// Recognises kernels of the form
//     k(a, b) = c · f(r²) + σ² δ_ab        (c: a `const` factor, σ²: a `white` term; both optional)
// with f a distance kernel without shape parameters (rbf, matern32, matern52, wendland; ARD or
// isotropic), e.g. the LASA recipe's const*matern32(ard)+white and ILoSA's const*rbf(ard)+white.
// For these the training objective builds K and every ∂K/∂ log θ factor in one pass over the
// pairs, instead of walking the kernel tree once per matrix (gp/exact_lml.cpp).
//
// Each kernel says which part of the form it is (Kernel::describe_scaled_distance): a distance
// kernel without shape parameters is the profile f, `const` the scale c, `white` the noise σ²,
// and a product or sum combines its operands' parts with the rules below. So a user's own
// DistanceKernel without shape parameters gets the fused objective with no further code.
#include <optional>

#include "kernels/distance_kernel.hpp"

namespace ilosa::kernels {

/// The whole form, or one part of it while a kernel tree describes itself (then any of the
/// three may be missing: profile null, scale_index or noise_index −1).
struct ScaledDistanceForm {
  const DistanceKernel* profile = nullptr;  ///< f and ℓ (a leaf of the matched kernel)
  int length_scale_index = 0;  ///< position of ℓ_1 (then ℓ_2, …) in log_hyperparameters()
  int scale_index = -1;        ///< position of log c, or −1 (c = 1)
  int noise_index = -1;        ///< position of log σ², or −1 (no white term)
  double scale = 1;            ///< c
  double noise = 0;            ///< σ²
};

/// The part a product of `left` and `right` (parts of the operands; `right`'s positions counted
/// from its own first, and the left operand has `left_parameters` hyper-parameters) is: c · f
/// when one operand is the scale alone and the other the profile alone; else false.
bool combine_scaled_distance_product(const ScaledDistanceForm& left, ScaledDistanceForm right,
                                     int left_parameters, ScaledDistanceForm& product);
/// The part a sum is: c · f + σ² when one operand is the noise alone and the other has the
/// profile and no noise; else false.
bool combine_scaled_distance_sum(const ScaledDistanceForm& left, ScaledDistanceForm right,
                                 int left_parameters, ScaledDistanceForm& sum);

/// The form of `kernel` if it has it, else nothing. The result points into `kernel`: valid
/// while it lives and has these hyper-parameters (match again after set_log_hyperparameters).
std::optional<ScaledDistanceForm> match_scaled_distance(const Kernel& kernel);

}  // namespace ilosa::kernels
