# The teaching session's core: inputs, event log, phases, and replay bit for bit (simulated and
# external robot). Test names carry the prefix "session." (`ctest -R session`).
add_executable(session_test event_log_test.cpp session_input_test.cpp teaching_session_test.cpp
  external_session_test.cpp)
target_link_libraries(session_test PRIVATE ilosa::session ilosa_test_support GTest::gtest_main
  ilosa_compile_options)
gtest_discover_tests(session_test TEST_PREFIX "session." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60)
