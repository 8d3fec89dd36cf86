ilosa_add_library(gp
  SOURCES dense_cholesky.cpp exact_gp.cpp exact_lml.cpp
  PUBLIC_DEPS ilosa::kernels Eigen3::Eigen
  PRIVATE_DEPS LAPACK::LAPACK BLAS::BLAS)
