# `cmake --install` yields a package: install into a scratch prefix, then configure, build and
# run a tiny consumer project that uses find_package(ilosa) and the ilosa:: targets.
# The consumer is built without sanitizers, so the test runs in normal builds only (it checks
# the packaging, which the sanitizer build does not change).
if(ILOSA_SANITIZE)
  return()
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
