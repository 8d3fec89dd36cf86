# The Python module's tests (pytest from Debian's python3-pytest), one CTest test per file, run
# with the interpreter the module was built for and the package from the build tree.
#
# Under the asan preset the module is instrumented but Debian's python3 is not, so the ASan
# runtime has to be loaded first: LD_PRELOAD of the compiler's libasan, and right after it
# libstdc++. python3 does not link libstdc++ (only the module does, loaded later by dlopen), and
# ASan resolves the real __cxa_throw behind its interceptor once, at start-up: without libstdc++
# already loaded it finds none, and the first C++ exception (every InvalidInput that becomes a
# ValueError) stops the process with "CHECK failed: real___cxa_throw != 0".
# Leak detection stays on, with the interpreter's and numpy's own blocks (left allocated at exit
# by design) suppressed by lsan-python.supp.in, which says why it cannot hide a leak of the module's
# C++. Every other ASan and UBSan check stays on and aborts the test.
if(NOT ILOSA_PYTHON_BUILT)
  return()
endif()
execute_process(COMMAND "${ILOSA_PYTHON_EXECUTABLE}" -c "import pytest, numpy"
  RESULT_VARIABLE python_test_modules OUTPUT_QUIET ERROR_QUIET)
if(NOT python_test_modules EQUAL 0)
  message(WARNING "Python tests skipped: ${ILOSA_PYTHON_EXECUTABLE} lacks pytest or numpy "
    "(Debian: python3-pytest python3-numpy)")
  return()
endif()

set(python_test_environment
  "PYTHONPATH=${ILOSA_PYTHON_PACKAGE_PARENT}"
  "ILOSA_CLI=$<TARGET_FILE:ilosa>"
  "ILOSA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "ILOSA_BUILD_DIR=${PROJECT_BINARY_DIR}"
  "OPENBLAS_NUM_THREADS=1")
if(ILOSA_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
    OUTPUT_VARIABLE libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(libstdcxx "${libstdcxx}" REALPATH)
  execute_process(COMMAND "${ILOSA_PYTHON_EXECUTABLE}" -c
    "import sys; print('python%d.%d' % sys.version_info[:2])"
    OUTPUT_VARIABLE python_name OUTPUT_STRIP_TRAILING_WHITESPACE)
  configure_file(lsan-python.supp.in lsan-python.supp @ONLY)
  list(APPEND python_test_environment "LD_PRELOAD=${libasan}:${libstdcxx}"
    "ASAN_OPTIONS=detect_leaks=1:malloc_context_size=2:abort_on_error=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_BINARY_DIR}/lsan-python.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "ILOSA_SANITIZED=1")
endif()

file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(file ${python_tests})
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME python_${name}
    COMMAND "${ILOSA_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${file}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_environment}"
    TIMEOUT 300)
endforeach()
