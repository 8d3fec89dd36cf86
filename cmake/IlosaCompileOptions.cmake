# Warnings, optimisation and sanitizers for every ilosa target (through ilosa_compile_options).
add_library(ilosa_compile_options INTERFACE)
target_compile_options(ilosa_compile_options INTERFACE -Wall -Wextra -Wpedantic)
if(ILOSA_WARNINGS_AS_ERRORS)
  target_compile_options(ilosa_compile_options INTERFACE -Werror)
endif()
if(ILOSA_NATIVE)
  # AVX-512 is left out: GCC 12 reports false "uninitialized" errors inside its own AVX-512
  # intrinsics when Eigen inlines them (GCC bug 105593), and on this machine's CPU AVX2+FMA
  # reaches the same memory-bound speed.
  target_compile_options(ilosa_compile_options INTERFACE -march=native -mno-avx512f)
endif()
if(ILOSA_SANITIZE)
  target_compile_options(ilosa_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ilosa_compile_options INTERFACE -fsanitize=address,undefined)
endif()
