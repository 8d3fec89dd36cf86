find_package(GTest REQUIRED)
include(GoogleTest)
# ilosa_add_test(<name> SOURCES ... DEPS ...): one GoogleTest executable, its tests in CTest.
function(ilosa_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} ilosa_test_support GTest::gtest_main
    ilosa_compile_options)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()
