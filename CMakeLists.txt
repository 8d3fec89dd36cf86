cmake_minimum_required(VERSION 3.25)
project(ilosa VERSION 0.1.0 LANGUAGES CXX)

# ILoSA-C++: interactive learning of stiffness and attractors.
# Each folder under src/ is one library target, exported as ilosa::<folder>.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ILOSA_WARNINGS_AS_ERRORS "Build with -Werror" ON)
option(ILOSA_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(ILOSA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILOSA_BUILD_TESTS "Build the tests" ON)
option(ILOSA_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ILOSA_BUILD_PYTHON "Build the Python module (where pybind11 and the Python headers are found)" ON)
option(ILOSA_BUILD_FUZZERS "Build the libFuzzer targets (clang; the `fuzz` preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/IlosaCompileOptions.cmake)
include(cmake/IlosaDependencies.cmake)
include(cmake/IlosaLibrary.cmake)

if(ILOSA_BUILD_TESTS)
  enable_testing()
  include(cmake/IlosaTesting.cmake)
endif()

# Libraries, lowest layer first (see docs/architecture.md).
foreach(layer common kernels hyperopt gp learners control tasks session transport viz experiments lasa report teach)
  if(EXISTS "${PROJECT_SOURCE_DIR}/src/${layer}/CMakeLists.txt")
    add_subdirectory(src/${layer})
  endif()
endforeach()

# ROS 1, when it is found (the transport layer above is plain C++ and built with the rest).
foreach(layer ros)
  if(EXISTS "${PROJECT_SOURCE_DIR}/src/${layer}/CMakeLists.txt")
    add_subdirectory(src/${layer})
  endif()
endforeach()

add_subdirectory(apps)
set(ILOSA_PYTHON_BUILT OFF)
if(ILOSA_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(ILOSA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ILOSA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ILOSA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(cmake/IlosaInstall.cmake)
