#pragma once
// Benchmark support: the C++ cost of one call, timed in a C++ loop, so that a Python benchmark
// can subtract it and report the binding's overhead alone (bench/python/). Timed in the calling
// thread's CPU time, as the Python side is (time.thread_time), so that time spent descheduled on
// a busy machine counts on neither side.
#include <ctime>

#include "common/errors.hpp"

namespace ilosa::python {

inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

template <typename Call>
double seconds_per_call(int repeats, Call&& call) {
  require(repeats >= 1, "repeats: must be >= 1, got ", repeats);
  call();  // warm-up: sizes workspaces
  const double start = thread_cpu_seconds();
  for (int i = 0; i < repeats; ++i) call();
  return (thread_cpu_seconds() - start) / repeats;
}

}  // namespace ilosa::python
