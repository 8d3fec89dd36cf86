ilosa_add_library(learners
  SOURCES
    config_io.cpp
    demonstration.cpp
    feedback_interpretation.cpp
    hyperparameter_training.cpp
    ilosa_learner.cpp
    impedance_shaping.cpp
    learner_config.cpp
    learner_state.cpp
    model_file.cpp
    orientation.cpp
    replay.cpp
    stabilizer.cpp
    update_rule.cpp
  PUBLIC_DEPS ilosa::gp ilosa::kernels ilosa::common Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
