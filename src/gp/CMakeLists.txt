# SuiteSparse CHOLMOD (Debian libsuitesparse-dev) for the compact regressor, private to this
# library (third_party_notes/suitesparse.md). Linked by its absolute path so that the installed
# static library's consumers need no find module for it.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
ilosa_add_library(gp
  SOURCES compact_gp.cpp dense_cholesky.cpp exact_gp.cpp exact_lml.cpp inducing_posterior.cpp
    large_buffers.cpp neighbour_grid.cpp regressor_registry.cpp sparse_fitc.cpp
    sparse_inducing.cpp sparse_vfe.cpp training.cpp
  PUBLIC_DEPS ilosa::kernels ilosa::hyperopt Eigen3::Eigen
  PRIVATE_DEPS LAPACK::LAPACK BLAS::BLAS ${CHOLMOD_LIBRARY})
target_include_directories(ilosa_gp SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
