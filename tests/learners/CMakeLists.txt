ilosa_add_test(learners_test
  SOURCES config_test.cpp components_test.cpp component_conformance_test.cpp
    demonstration_csv_test.cpp learner_test.cpp
    model_file_test.cpp regressor_learner_test.cpp
  DEPS ilosa::learners)
ilosa_add_test(learners_replay_test SOURCES reference_replay_test.cpp DEPS ilosa::learners)
# Counts heap allocations by interposing malloc: its own executable, and skipped under ASan.
ilosa_add_test(learners_allocation_test SOURCES command_allocation_test.cpp DEPS ilosa::learners)
# Runs the `ilosa` program itself.
ilosa_add_test(learners_cli_test SOURCES cli_test.cpp
  DEPS ilosa::common Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(learners_cli_test PRIVATE ILOSA_EXE="$<TARGET_FILE:ilosa>")
add_dependencies(learners_cli_test ilosa)
