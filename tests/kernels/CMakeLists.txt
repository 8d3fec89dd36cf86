ilosa_add_test(kernels_test
  SOURCES kernel_values_test.cpp kernel_registry_test.cpp
    kernel_fast_path_test.cpp kernel_conformance_test.cpp
  DEPS ilosa::kernels)
