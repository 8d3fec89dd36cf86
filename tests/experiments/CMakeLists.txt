ilosa_add_test(experiments_test
  SOURCES atlas_plan_test.cpp config_test.cpp metrics_test.cpp plan_test.cpp reflex_record_test.cpp
    protocol_test.cpp episode_metrics_test.cpp
  DEPS ilosa::experiments)
# Names checked against their registries where configs are read (learner, experiment, LASA).
ilosa_add_test(names_at_the_edge_test SOURCES names_at_the_edge_test.cpp
  DEPS ilosa::experiments ilosa::lasa)
# The worked examples of docs/extending.md (a task, kernel, update rule, stabiliser, optimiser)
# registered from outside the library and run in an episode by name.
ilosa_add_test(user_extensions_test SOURCES user_extensions_test.cpp DEPS ilosa::experiments)
# Runs the `ilosa` program on the quick modes of the default configs (one run per task).
ilosa_add_test(experiments_cli_test SOURCES cli_test.cpp
  DEPS ilosa::common nlohmann_json::nlohmann_json)
target_compile_definitions(experiments_cli_test PRIVATE ILOSA_EXE="$<TARGET_FILE:ilosa>")
add_dependencies(experiments_cli_test ilosa)

# The quick atlas (`ilosa atlas --quick`: 16 runs over the four tasks) end to end, and the same
# slice submitted to a single-node Slurm cluster started by the test, whose merged summary must
# equal the local one: the local run is a fixture, so the atlas runs once locally per CI job.
# Not in the sanitizer build: the slice takes minutes there, and its code is instrumented by the
# unit tests (atlas_plan_test: plans, skip rules, runs.csv, Slurm scripts and resume; the report
# test: the atlas's analysis and heat maps).
if(NOT ILOSA_SANITIZE)
  set(atlas_quick_dir ${CMAKE_CURRENT_BINARY_DIR}/atlas_quick)
  add_test(NAME experiments.atlas_quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atlas_quick_check.sh $<TARGET_FILE:ilosa>
      ${PROJECT_SOURCE_DIR} ${atlas_quick_dir})
  set_tests_properties(experiments.atlas_quick PROPERTIES TIMEOUT 600
    FIXTURES_SETUP atlas_quick_result)
  add_test(NAME experiments.atlas_slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atlas_slurm_check.sh $<TARGET_FILE:ilosa>
      ${PROJECT_SOURCE_DIR} ${atlas_quick_dir})
  set_tests_properties(experiments.atlas_slurm PROPERTIES TIMEOUT 600
    FIXTURES_REQUIRED atlas_quick_result SKIP_RETURN_CODE 77)
endif()
# `ilosa sweep --slurm --dry-run` and the bad-option errors of --slurm and `ilosa atlas` (no
# cluster, no runs: seconds, also under the sanitizers).
add_test(NAME experiments.slurm_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cli_check.sh $<TARGET_FILE:ilosa>
    ${PROJECT_SOURCE_DIR})
# The same run on one and on two OpenBLAS threads gives the same bytes (seconds).
add_test(NAME experiments.blas_thread_independence
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blas_threads_check.sh $<TARGET_FILE:ilosa>
    ${PROJECT_SOURCE_DIR})
set_tests_properties(experiments.blas_thread_independence PROPERTIES TIMEOUT 300)
