#pragma once
// Counts heap allocations for the allocation-free tests of the 1 kHz paths, by interposing
// malloc in the test executable (glibc's __libc_malloc does the work). Defines malloc itself:
// include it in exactly one translation unit of a test executable. AddressSanitizer replaces
// malloc on its own, so under ASan nothing is interposed and ILOSA_UNDER_ASAN is 1: the tests
// skip themselves there.
#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define ILOSA_UNDER_ASAN 1
#else
#define ILOSA_UNDER_ASAN 0
#endif

namespace {
std::atomic<long> malloc_calls{0};
}

#if !ILOSA_UNDER_ASAN
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif
