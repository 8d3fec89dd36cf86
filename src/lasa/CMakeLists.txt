ilosa_add_library(lasa
  SOURCES dynamical_system.cpp lasa_config.cpp metrics.cpp rollout.cpp shape_data.cpp
    shape_run.cpp figures.cpp
  PUBLIC_DEPS ilosa::learners ilosa::gp ilosa::kernels ilosa::common Eigen3::Eigen
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS ilosa::viz yaml-cpp)
