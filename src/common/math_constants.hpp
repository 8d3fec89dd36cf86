#pragma once
// The numbers every layer shares, defined once: π (M_PI is POSIX, not C++17), and the splitmix64
// generator (Steele, Lea & Flood 2014) whose draws are the same on every platform and standard
// library, so that every seeded stream of the project reproduces anywhere.
#include <cstdint>

namespace ilosa {

inline constexpr double kPi = 3.14159265358979323846;

/// splitmix64's increment (2⁶⁴ / golden ratio) and output mix, a bijection of 64 bits.
inline constexpr std::uint64_t kSplitMix64Increment = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
/// Advances `state` by the increment and returns its mix: the next draw of the generator.
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) {
  return splitmix64_mix(state += kSplitMix64Increment);
}

}  // namespace ilosa
