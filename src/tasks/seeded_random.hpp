#pragma once
// A small seeded generator (splitmix64, Box–Muller) whose draws are the same on every platform
// and standard library (std::normal_distribution is not), so that a task's varied paths and a
// teacher's noise reproduce from their seeds anywhere, as control::RandomForceDisturbance does.
#include <cmath>
#include <cstdint>

#include "common/math_constants.hpp"

namespace ilosa::tasks {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}
  /// A generator for one purpose derived from a seed and up to two indices (a demonstration, a
  /// user), so that streams for different indices do not overlap.
  static SeededRandom derived(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0) {
    SeededRandom mix(seed ^ (kSplitMix64Increment * (a + 1)) ^ (0xBF58476D1CE4E5B9ULL * (b + 1)));
    return SeededRandom(mix.next());
  }
  std::uint64_t next() { return splitmix64_next(state_); }
  /// Uniform in [0, 1).
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform01(); }
  double standard_normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace ilosa::tasks
