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
    reflexes.cpp
    motion_peaks.cpp
    table.cpp
    simbody_panda.cpp
    simbody_scene.cpp
    simbody_arm_model.cpp
  PUBLIC_DEPS ilosa::common Eigen3::Eigen
  PRIVATE_DEPS SimTKsimbody SimTKmath SimTKcommon)

# Debian's Simbody 3.7 is built without NDEBUG, and some of its inline header code differs with
# NDEBUG (class layouts seen through inlined members): a Release translation unit that includes
# Simbody with -DNDEBUG crashes inside realizeTopology(). Compile those files as Simbody was.
# GCC 12 with the sanitizers reports a false -Warray-bounds inside Simbody's Rotation (a strided
# Row view of a Mat33, inlined into these files); it is off for them only.
set_source_files_properties(simbody_panda.cpp simbody_scene.cpp simbody_arm_model.cpp
  PROPERTIES COMPILE_OPTIONS "-UNDEBUG;-Wno-array-bounds")
