# libFuzzer targets for every reader of user input (docs/fuzzing.md). Built by the `fuzz` preset
# (clang, -DILOSA_BUILD_FUZZERS=ON), which instruments the libraries for coverage and runs them
# under AddressSanitizer + UndefinedBehaviorSanitizer; scripts/fuzz.sh runs each target.
set(ILOSA_FUZZ_TARGETS "")
function(ilosa_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} ilosa_compile_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(ILOSA_FUZZ_TARGETS ${ILOSA_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

ilosa_add_fuzzer(kernel_spec_fuzzer DEPS ilosa::kernels)
ilosa_add_fuzzer(csv_table_fuzzer DEPS ilosa::common)
ilosa_add_fuzzer(experiment_config_fuzzer DEPS ilosa::experiments)
ilosa_add_fuzzer(learner_config_fuzzer DEPS ilosa::learners)
ilosa_add_fuzzer(lasa_config_fuzzer DEPS ilosa::lasa)
ilosa_add_fuzzer(model_file_fuzzer DEPS ilosa::learners)
ilosa_add_fuzzer(events_fuzzer DEPS ilosa::learners)
target_compile_definitions(events_fuzzer PRIVATE
  ILOSA_FUZZ_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/models/small_model.json")
add_custom_target(fuzzers DEPENDS ${ILOSA_FUZZ_TARGETS})
