ilosa_add_test(control_test
  SOURCES
    panda_model_test.cpp
    cartesian_impedance_controller_test.cpp
    external_forces_test.cpp
    simbody_panda_test.cpp
    simbody_scene_test.cpp
  DEPS ilosa::control)
