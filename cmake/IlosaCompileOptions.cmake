# Warnings, optimisation and sanitizers for every ilosa target (through ilosa_compile_options).
add_library(ilosa_compile_options INTERFACE)
target_compile_options(ilosa_compile_options INTERFACE -Wall -Wextra -Wpedantic)
if(ILOSA_WARNINGS_AS_ERRORS)
  target_compile_options(ilosa_compile_options INTERFACE -Werror)
endif()
if(ILOSA_NATIVE)
  target_compile_options(ilosa_compile_options INTERFACE -march=native)
endif()
if(ILOSA_SANITIZE)
  target_compile_options(ilosa_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ilosa_compile_options INTERFACE -fsanitize=address,undefined)
endif()
# GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsics when they
# are inlined into Eigen (GCC bug 105593); the warning is off for GCC only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(ilosa_compile_options INTERFACE -Wno-maybe-uninitialized)
endif()
