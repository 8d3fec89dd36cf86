#pragma once
// Benchmark support: the C++ cost of one call, timed in a C++ loop, so that a Python benchmark
// can subtract it and report the binding's overhead alone (bench/python/).
#include <chrono>

#include "common/errors.hpp"

namespace ilosa::python {

template <typename Call>
double seconds_per_call(int repeats, Call&& call) {
  require(repeats >= 1, "repeats: must be >= 1, got ", repeats);
  call();  // warm-up: sizes workspaces
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) call();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count() / repeats;
}

}  // namespace ilosa::python
