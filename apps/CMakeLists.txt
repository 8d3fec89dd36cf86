# The `ilosa` command-line program. Each subcommand is one file that registers itself with
# ILOSA_REGISTER_COMMAND; add the file and its library here.
add_executable(ilosa
  ilosa/main.cpp
  ilosa/command_registry.cpp
  ilosa/command_sim.cpp
  ilosa/command_gp_train.cpp
  ilosa/command_train.cpp ilosa/command_replay.cpp
)
target_link_libraries(ilosa PRIVATE ilosa::control)
target_link_libraries(ilosa PRIVATE ilosa::gp)
target_link_libraries(ilosa PRIVATE ilosa::learners)
target_link_libraries(ilosa PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json ilosa::common
  ilosa_compile_options)
target_include_directories(ilosa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS ilosa RUNTIME DESTINATION bin)
