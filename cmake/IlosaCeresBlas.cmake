# One BLAS for every program and the Python module: OpenBLAS (BLA_VENDOR in
# IlosaDependencies.cmake and ilosaConfig.cmake).
#
# Debian 12's libceres-dev depends on libatlas-base-dev, and its CeresTargets.cmake lists, in
# Ceres::ceres's INTERFACE_LINK_LIBRARIES, the BLAS its build machine found by absolute path:
# liblapack.so, libblas.so, ATLAS's libf77blas.so and libatlas.so. Whatever links Ceres then has
# ATLAS among its libraries, and the order in which CMake writes them decides whether the dynamic
# linker binds dgemm_, dtrsm_, ... (called by LAPACK's dpotrf_, dpotri_) to ATLAS or to OpenBLAS:
# the `ilosa` program got ATLAS's, the module OpenBLAS's, so their factorisations differed in the
# last bits and the same training gave model files that were equal only to round-off. Ceres needs
# nothing ATLAS-specific (only the reference BLAS/LAPACK symbols, which OpenBLAS exports), so its
# BLAS and LAPACK are replaced here by the ones found with BLA_VENDOR.
function(ilosa_link_ceres_to_our_blas)
  if(NOT TARGET Ceres::ceres OR NOT TARGET BLAS::BLAS OR NOT TARGET LAPACK::LAPACK)
    message(FATAL_ERROR "ilosa_link_ceres_to_our_blas: find Ceres, BLAS and LAPACK first")
  endif()
  get_target_property(libraries Ceres::ceres INTERFACE_LINK_LIBRARIES)
  set(kept "")
  foreach(library IN LISTS libraries)
    # Any BLAS or LAPACK named by path: reference, ATLAS (f77blas, cblas, atlas, lapack_atlas),
    # OpenBLAS, MKL's runtime names. The targets below take their place.
    if(library MATCHES "/lib(blas|cblas|f77blas|atlas|satlas|tatlas|lapack|lapack_atlas|openblas)[^/]*\\.(so|a)")
      continue()
    endif()
    list(APPEND kept "${library}")
  endforeach()
  list(APPEND kept LAPACK::LAPACK BLAS::BLAS)
  set_property(TARGET Ceres::ceres PROPERTY INTERFACE_LINK_LIBRARIES "${kept}")
endfunction()
