ilosa_add_test(transport_test SOURCES remote_command_test.cpp command_guard_test.cpp
  remote_session_test.cpp spacenav_test.cpp
  DEPS ilosa::transport)
