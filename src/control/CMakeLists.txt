# The robot side: Robot interface, Cartesian impedance controller (plain Eigen), the nominal
# Panda model and the Simbody simulation. Simbody is found and linked here, privately: no public
# header includes it (SimbodyPanda is a pimpl).
find_package(Simbody REQUIRED CONFIG)

ilosa_add_library(control
  SOURCES
    panda_parameters.cpp
    panda_model.cpp
    impedance_command.cpp
    cartesian_impedance_controller.cpp
    external_forces.cpp
    simbody_panda.cpp
    simbody_scene.cpp
    simbody_arm_model.cpp
  PUBLIC_DEPS ilosa::common Eigen3::Eigen
  PRIVATE_DEPS SimTKsimbody SimTKmath SimTKcommon)

# Debian's Simbody 3.7 is built without NDEBUG, and some of its inline header code differs with
# NDEBUG (class layouts seen through inlined members): a Release translation unit that includes
# Simbody with -DNDEBUG crashes inside realizeTopology(). Compile those files as Simbody was.
set_source_files_properties(simbody_panda.cpp simbody_scene.cpp simbody_arm_model.cpp
  PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
