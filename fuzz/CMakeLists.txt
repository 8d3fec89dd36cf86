# libFuzzer targets for every reader of user input (docs/fuzzing.md). Built by the `fuzz` preset
# (clang, -DILOSA_BUILD_FUZZERS=ON), which instruments the libraries for coverage and runs them
# under AddressSanitizer + UndefinedBehaviorSanitizer; scripts/fuzz.sh runs each target.
#
# Each target links only the libraries its reader needs, so that the fuzz build (cold in CI)
# stays small. Where a reader's library would bring a much larger build than the reader itself
# (the LASA config reader in ilosa::lasa pulls in the figures and OpenCV; the teaching page's
# request parser in ilosa::teach pulls in the report and the HTTP server), the reader's source
# file is compiled into the target instead: SOURCES.
set(ILOSA_FUZZ_TARGETS "")
function(ilosa_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} ilosa_compile_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${ILOSA_ISA_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(ILOSA_FUZZ_TARGETS ${ILOSA_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

set(src ${PROJECT_SOURCE_DIR}/src)
ilosa_add_fuzzer(kernel_spec_fuzzer DEPS ilosa::kernels)
ilosa_add_fuzzer(csv_table_fuzzer DEPS ilosa::common)
ilosa_add_fuzzer(experiment_config_fuzzer DEPS ilosa::experiments)
ilosa_add_fuzzer(learner_config_fuzzer DEPS ilosa::learners)
# The LASA reader checks kernel, regressor, optimiser and stabiliser names against their
# registries, which live in ilosa::learners and what it links (ilosa::hyperopt through ilosa::gp).
ilosa_add_fuzzer(lasa_config_fuzzer SOURCES ${src}/lasa/lasa_config.cpp
  DEPS ilosa::learners ilosa::common nlohmann_json::nlohmann_json yaml-cpp)
ilosa_add_fuzzer(model_file_fuzzer DEPS ilosa::learners)
ilosa_add_fuzzer(events_fuzzer DEPS ilosa::learners)
target_compile_definitions(events_fuzzer PRIVATE
  ILOSA_FUZZ_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/models/small_model.json")
ilosa_add_fuzzer(teach_api_fuzzer SOURCES ${src}/teach/api_requests.cpp DEPS ilosa::session)
ilosa_add_fuzzer(event_log_fuzzer DEPS ilosa::session)
if(TARGET ilosa::ros_messages)
  ilosa_add_fuzzer(ros_messages_fuzzer DEPS ilosa::ros_messages ilosa::transport)
else()
  message(STATUS "ROS 1 not found: ros_messages_fuzzer is not built")
endif()
add_custom_target(fuzzers DEPENDS ${ILOSA_FUZZ_TARGETS})
