find_package(benchmark REQUIRED)
# ilosa_add_benchmark(<name> SOURCES ... DEPS ...): a Google Benchmark program (not run by CTest).
function(ilosa_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark ilosa_compile_options)
endfunction()

foreach(folder gp hyperopt learners control tasks viz experiments lasa report ros)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt")
    add_subdirectory(${folder})
  endif()
endforeach()
