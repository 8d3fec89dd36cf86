# Test support shared by every test folder: matrix comparisons, finite differences, fixtures.
add_library(ilosa_test_support INTERFACE)
# examples/: the worked examples of docs/extending.md, which the tests compile and register.
target_include_directories(ilosa_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(ilosa_test_support INTERFACE Eigen3::Eigen GTest::gtest)
target_compile_definitions(ilosa_test_support INTERFACE
  ILOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(folder common kernels hyperopt gp learners control tasks session viz experiments lasa report teach apps install python
    docs)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt")
    add_subdirectory(${folder})
  endif()
endforeach()
foreach(folder transport ros)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt")
    add_subdirectory(${folder})
  endif()
endforeach()
