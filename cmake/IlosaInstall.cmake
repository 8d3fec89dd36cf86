# `cmake --install` yields a package that find_package(ilosa) finds, with ilosa::<lib> targets.
include(CMakePackageConfigHelpers)
install(EXPORT ilosaTargets NAMESPACE ilosa:: DESTINATION lib/cmake/ilosa)
configure_package_config_file(cmake/ilosaConfig.cmake.in
  "${PROJECT_BINARY_DIR}/ilosaConfig.cmake" INSTALL_DESTINATION lib/cmake/ilosa)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ilosaConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/ilosaConfig.cmake" "${PROJECT_BINARY_DIR}/ilosaConfigVersion.cmake"
  DESTINATION lib/cmake/ilosa)
