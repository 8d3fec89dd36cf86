ilosa_add_library(kernels
  SOURCES
    kernel.cpp
    distance_kernel.cpp
    distance_kernels.cpp
    constant_kernels.cpp
    composite_kernels.cpp
    kernel_arguments.cpp
    kernel_spec_lexer.cpp
    kernel_registry.cpp
    scaled_distance_form.cpp
  PUBLIC_DEPS ilosa::common Eigen3::Eigen)
