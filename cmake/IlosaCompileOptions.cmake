# Warnings, optimisation and sanitizers for every ilosa target (through ilosa_compile_options).
add_library(ilosa_compile_options INTERFACE)
target_compile_options(ilosa_compile_options INTERFACE -Wall -Wextra -Wpedantic)
if(ILOSA_WARNINGS_AS_ERRORS)
  target_compile_options(ilosa_compile_options INTERFACE -Werror)
endif()
# The instruction set is part of the libraries' ABI (Eigen aligns and lays out fixed-size types
# by it), so ilosa_add_library makes these flags PUBLIC: an installed package passes them on to
# the projects that use it. AVX-512 is left out: GCC 12 reports false "uninitialized" errors
# inside its own AVX-512 intrinsics when Eigen inlines them (GCC bug 105593), and on this
# machine's CPU AVX2+FMA reaches the same memory-bound speed.
set(ILOSA_ISA_FLAGS "")
if(ILOSA_NATIVE)
  set(ILOSA_ISA_FLAGS -march=native -mno-avx512f)
  target_compile_options(ilosa_compile_options INTERFACE ${ILOSA_ISA_FLAGS})
endif()
if(ILOSA_SANITIZE)
  target_compile_options(ilosa_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ilosa_compile_options INTERFACE -fsanitize=address,undefined)
endif()
if(ILOSA_BUILD_FUZZERS)
  # Coverage feedback for libFuzzer in every library the fuzz targets reach.
  target_compile_options(ilosa_compile_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
