# Solver-neutral optimisation: Objective, Bounds, Optimizer, statuses, multi-start, and the
# NLopt and Ceres L-BFGS backends. NLopt and Ceres are PRIVATE: no public header includes them
# (third_party_notes/nlopt.md, ceres.md). cmake/ilosaConfig.cmake.in finds them again for
# consumers of the installed static library.

# Debian ships two NLopt configs, the C build (target NLopt::nlopt, found first) and the C++
# build from libnlopt-cxx-dev (NLopt::nlopt_cxx). Both export the same C API and the same
# L-BFGS; use whichever the search finds. GLOBAL lets tests/hyperopt name the targets too.
find_package(NLopt 2.7 REQUIRED CONFIG GLOBAL)
if(TARGET NLopt::nlopt_cxx)
  set(ILOSA_NLOPT_TARGET NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(ILOSA_NLOPT_TARGET NLopt::nlopt)
else()
  message(FATAL_ERROR "NLopt ${NLopt_VERSION} at ${NLopt_DIR} defines neither NLopt::nlopt nor "
                      "NLopt::nlopt_cxx")
endif()
find_package(Ceres 2.1 REQUIRED GLOBAL)
include("${PROJECT_SOURCE_DIR}/cmake/IlosaCeresBlas.cmake")
ilosa_link_ceres_to_our_blas()
install(FILES "${PROJECT_SOURCE_DIR}/cmake/IlosaCeresBlas.cmake" DESTINATION lib/cmake/ilosa)

ilosa_add_library(hyperopt
  SOURCES
    bounds.cpp
    bound_corner_probe.cpp
    shared_evaluation_cache.cpp
    status.cpp
    optimizer_options.cpp
    optimization_summary.cpp
    optimizer.cpp
    evaluation_tracker.cpp
    logistic_box.cpp
    nlopt_lbfgs.cpp
    ceres_lbfgs.cpp
    registry.cpp
    multistart.cpp
  PUBLIC_DEPS ilosa::common Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS ${ILOSA_NLOPT_TARGET} Ceres::ceres)
