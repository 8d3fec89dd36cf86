# Tests of the tasks and the scripted teacher. Test names carry the prefix "tasks." so that
# `ctest -R tasks` selects them (the same executable setup as ilosa_add_test, plus the prefix).
add_executable(tasks_test
  task_parameters_test.cpp
  task_intent_test.cpp
  teacher_profile_test.cpp
  unplug_task_test.cpp
  push_box_task_test.cpp
  teacher_test.cpp
  wipe_board_test.cpp
  insert_plug_test.cpp
  scene_contact_test.cpp)
target_link_libraries(tasks_test PRIVATE ilosa::tasks ilosa_test_support GTest::gtest_main
  ilosa_compile_options)
gtest_discover_tests(tasks_test TEST_PREFIX "tasks." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60)
