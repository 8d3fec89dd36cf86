# The browser front end: the HTTP API against a real server on a free loopback port (in release
# and under the sanitizers: the browser test below exercises the same server only in release),
# the page's input mapping (node), and the end-to-end test in headless chromium.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB_TEST REQUIRED cpp-httplib)
add_executable(teach_test teach_server_test.cpp api_requests_test.cpp)
target_link_libraries(teach_test PRIVATE ilosa::teach ilosa_test_support GTest::gtest_main
  ilosa_compile_options ${HTTPLIB_TEST_LINK_LIBRARIES})
target_compile_options(teach_test PRIVATE ${HTTPLIB_TEST_CFLAGS_OTHER})
# Real time: the server's loop keeps the clock, so these run alone.
gtest_discover_tests(teach_test TEST_PREFIX "teach." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
# Playback of a recorded run: not real-time, runs beside other tests.
add_executable(view_test view_test.cpp)
target_link_libraries(view_test PRIVATE ilosa::teach GTest::gtest_main ilosa_compile_options
  ${HTTPLIB_TEST_LINK_LIBRARIES})
target_compile_options(view_test PRIVATE ${HTTPLIB_TEST_CFLAGS_OTHER})
gtest_discover_tests(view_test TEST_PREFIX "teach." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60)

find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME teach.input_mapping COMMAND ${NODE_EXECUTABLE} web/test/input_mapping_test.mjs
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The browser test drives the release build's server in headless chromium; under the
  # sanitizers the same server code runs in teach_test above (a sanitized server in a browser
  # test would only slow the page past its timeouts).
  if(NOT ILOSA_SANITIZE)
    add_test(NAME teach.browser_end_to_end
      COMMAND ${NODE_EXECUTABLE} web/test/teach_e2e.mjs $<TARGET_FILE:ilosa>
        ${CMAKE_CURRENT_BINARY_DIR}/browser_e2e ${CMAKE_CURRENT_BINARY_DIR}/teach.png
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(teach.browser_end_to_end PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
    # Playback in the page: the slider moves the drawn robot (a recorded run, no real time).
    add_test(NAME teach.view_browser
      COMMAND ${NODE_EXECUTABLE} web/test/view_e2e.mjs $<TARGET_FILE:ilosa>
        tests/teach/data/run-unplug ${CMAKE_CURRENT_BINARY_DIR}/view.png
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(teach.view_browser PROPERTIES TIMEOUT 180)
  endif()
endif()
