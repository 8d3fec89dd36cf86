# The hyperopt tests include nlopt.h and ceres/types.h to walk every result code. NLopt's target
# name depends on which config src/hyperopt/CMakeLists.txt found.
ilosa_add_test(hyperopt_test
  SOURCES
    status_test.cpp
    bounds_test.cpp
    optimizer_options_test.cpp
    optimization_summary_test.cpp
    evaluation_tracker_test.cpp
    logistic_box_test.cpp
    nlopt_lbfgs_test.cpp
    ceres_lbfgs_test.cpp
    optimizer_conformance_test.cpp
    registry_test.cpp
    multistart_test.cpp
    bound_corner_probe_test.cpp
  DEPS ilosa::hyperopt Ceres::ceres
    $<TARGET_NAME_IF_EXISTS:NLopt::nlopt_cxx> $<TARGET_NAME_IF_EXISTS:NLopt::nlopt>)
