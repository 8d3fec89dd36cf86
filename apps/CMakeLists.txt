# The `ilosa` command-line program. Each subcommand is one file, ilosa/command_<name>.cpp, that
# registers itself with ILOSA_REGISTER_COMMAND: adding the file is enough (the glob is re-checked
# at every build), so the subcommands of different layers never edit this list.
file(GLOB ilosa_command_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ilosa/command_*.cpp")
add_executable(ilosa ilosa/main.cpp ilosa/command_registry.cpp ilosa/output_paths.cpp
  ${ilosa_command_sources})
# Every library layer that exists (see the layer list in the top-level CMakeLists.txt).
foreach(layer common kernels hyperopt gp learners control tasks session viz experiments lasa report teach)
  if(TARGET ilosa::${layer})
    target_link_libraries(ilosa PRIVATE ilosa::${layer})
  endif()
endforeach()
foreach(layer transport ros)
  if(TARGET ilosa::${layer})
    target_link_libraries(ilosa PRIVATE ilosa::${layer})
  endif()
endforeach()
target_link_libraries(ilosa PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json ilosa_compile_options)
target_include_directories(ilosa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS ilosa RUNTIME DESTINATION bin)

# The ROS subcommands (sim-ros, ros-node, ros-ctl) exist only when ROS was found (src/ros).
# They are compiled into the program itself, not into a library, so no linker drops their
# self-registering statics.
if(TARGET ilosa::ros)
  file(GLOB ilosa_ros_command_sources CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/ilosa/ros/command_*.cpp")
  target_sources(ilosa PRIVATE ilosa/ros/stop_signals.cpp)
  target_sources(ilosa PRIVATE ${ilosa_ros_command_sources})
endif()
