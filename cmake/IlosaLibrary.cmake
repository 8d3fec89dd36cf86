# ilosa_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Defines target ilosa_<name> with alias ilosa::<name>. Headers live beside the sources in
# src/<name>/ and are included as "<name>/header.hpp" (src/ is the include root).
function(ilosa_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(ilosa_${name} ${ARG_SOURCES})
  add_library(ilosa::${name} ALIAS ilosa_${name})
  set_target_properties(ilosa_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ilosa_${name})
  target_include_directories(ilosa_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:include/ilosa>)
  target_link_libraries(ilosa_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
    $<BUILD_INTERFACE:ilosa_compile_options>)
  target_compile_options(ilosa_${name} PUBLIC ${ILOSA_ISA_FLAGS})
  file(GLOB headers "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp")
  install(FILES ${headers} DESTINATION include/ilosa/${name})
  install(TARGETS ilosa_${name} EXPORT ilosaTargets
    ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
endfunction()
