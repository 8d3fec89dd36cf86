# Command-line contracts, run against the built `ilosa` program.
add_test(NAME cli_gp_train COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gp_train_cli_test.sh $<TARGET_FILE:ilosa>)
# kill -9 at seeded moments during train, run and sweep; resume; two writers in one folder.
add_test(NAME cli_crash_safety
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/crash_safety_test.py $<TARGET_FILE:ilosa> 7)
set_tests_properties(cli_crash_safety PROPERTIES TIMEOUT 900)
add_test(NAME cli_hostile_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input_cli_test.sh $<TARGET_FILE:ilosa>)
# run, sweep, merge, paper and lasa refused early leave no output folder behind.
add_test(NAME cli_failed_commands
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/failed_commands_cli_test.sh $<TARGET_FILE:ilosa>)
# Misspelt names in configs and options: exit 2 naming the field and the known names, nothing run.
add_test(NAME cli_names_at_the_edge
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/names_cli_test.sh $<TARGET_FILE:ilosa>)
# The worked subcommand of docs/extending.md: the `ilosa` main and command registry with that one
# command file, as a program of its own, run through its options and its errors.
add_executable(ilosa_kernel_info_example
  ${PROJECT_SOURCE_DIR}/apps/ilosa/main.cpp
  ${PROJECT_SOURCE_DIR}/apps/ilosa/command_registry.cpp
  ${PROJECT_SOURCE_DIR}/examples/extending/command_kernel_info.cpp)
target_include_directories(ilosa_kernel_info_example PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(ilosa_kernel_info_example PRIVATE ilosa::gp ilosa::kernels ilosa::common
  CLI11::CLI11 ilosa_compile_options)
add_test(NAME cli_extending_subcommand
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extending_subcommand_test.sh
    $<TARGET_FILE:ilosa_kernel_info_example>)
