ilosa_add_test(lasa_test
  SOURCES data_test.cpp dynamical_system_test.cpp metrics_test.cpp rollout_test.cpp
  DEPS ilosa::lasa)
# Runs the `ilosa` program itself.
ilosa_add_test(lasa_cli_test SOURCES cli_test.cpp
  DEPS ilosa::common Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(lasa_cli_test PRIVATE ILOSA_EXE="$<TARGET_FILE:ilosa>")
add_dependencies(lasa_cli_test ilosa)
