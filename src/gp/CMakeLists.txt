ilosa_add_library(gp
  SOURCES dense_cholesky.cpp exact_gp.cpp exact_lml.cpp large_buffers.cpp regressor_registry.cpp
    inducing_posterior.cpp sparse_fitc.cpp sparse_inducing.cpp sparse_vfe.cpp training.cpp
  PUBLIC_DEPS ilosa::kernels ilosa::hyperopt Eigen3::Eigen
  PRIVATE_DEPS LAPACK::LAPACK BLAS::BLAS)
