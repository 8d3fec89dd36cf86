find_package(Simbody REQUIRED CONFIG)
# simbody_reference_bench.cpp builds a bare Simbody chain to compare Simbody's integrator with
# the simulator's own stepping; like src/control it must see Simbody's headers without NDEBUG.
ilosa_add_benchmark(control_bench
  SOURCES control_bench.cpp simbody_reference_bench.cpp
  DEPS ilosa::control SimTKsimbody SimTKmath SimTKcommon)
set_source_files_properties(simbody_reference_bench.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG;-Wno-array-bounds")
