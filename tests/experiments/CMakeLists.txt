ilosa_add_test(experiments_test
  SOURCES atlas_plan_test.cpp config_test.cpp metrics_test.cpp plan_test.cpp
  DEPS ilosa::experiments)
# Runs the `ilosa` program on the quick modes of the default configs (one run per task).
ilosa_add_test(experiments_cli_test SOURCES cli_test.cpp
  DEPS ilosa::common nlohmann_json::nlohmann_json)
target_compile_definitions(experiments_cli_test PRIVATE ILOSA_EXE="$<TARGET_FILE:ilosa>")
add_dependencies(experiments_cli_test ilosa)
