#pragma once
// Shared helpers of the control tests: seeded random joint configurations inside the limits.
#include <cstdint>
#include <random>

#include "control/panda_parameters.hpp"

namespace ilosa::control::testing {

/// Joint positions drawn uniformly within the limits shrunk by `margin_rad`.
inline Vector7d random_configuration(std::mt19937_64& rng, double margin_rad = 0.1) {
  const PandaParameters& p = panda_parameters();
  Vector7d q;
  for (int i = 0; i < kNumJoints; ++i) {
    std::uniform_real_distribution<double> u(p.q_min_rad[i] + margin_rad,
                                             p.q_max_rad[i] - margin_rad);
    q[i] = u(rng);
  }
  return q;
}

inline Vector7d random_velocity(std::mt19937_64& rng, double max_rad_per_s) {
  std::uniform_real_distribution<double> u(-max_rad_per_s, max_rad_per_s);
  Vector7d qd;
  for (int i = 0; i < kNumJoints; ++i) qd[i] = u(rng);
  return qd;
}

}  // namespace ilosa::control::testing
