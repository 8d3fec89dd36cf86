#pragma once
// Recognises kernels of the form
//     k(a, b) = c · f(r²) + σ² δ_ab        (c: a `const` factor, σ²: a `white` term; both optional)
// with f a distance kernel without shape parameters (rbf, matern32, matern52, wendland; ARD or
// isotropic), e.g. the LASA recipe's const*matern32(ard)+white and ILoSA's const*rbf(ard)+white.
// For these the training objective builds K and every ∂K/∂ log θ factor in one pass over the
// pairs, instead of walking the kernel tree once per matrix (gp/exact_lml.cpp).
#include <optional>

#include "kernels/distance_kernel.hpp"

namespace ilosa::kernels {

struct ScaledDistanceForm {
  const DistanceKernel* profile = nullptr;  ///< f and ℓ (a leaf of the matched kernel)
  int length_scale_index = 0;  ///< position of ℓ_1 (then ℓ_2, …) in log_hyperparameters()
  int scale_index = -1;        ///< position of log c, or −1 (c = 1)
  int noise_index = -1;        ///< position of log σ², or −1 (no white term)
  double scale = 1;            ///< c
  double noise = 0;            ///< σ²
};

/// The form of `kernel` if it has it, else nothing. The result points into `kernel`: valid
/// while it lives and has these hyper-parameters (match again after set_log_hyperparameters).
std::optional<ScaledDistanceForm> match_scaled_distance(const Kernel& kernel);

}  // namespace ilosa::kernels
