ilosa_add_test(control_test
  SOURCES
    panda_model_test.cpp
    cartesian_impedance_controller_test.cpp
    external_forces_test.cpp
    simbody_panda_test.cpp
    simbody_scene_test.cpp
    reflexes_test.cpp
    motion_peaks_test.cpp
    table_test.cpp
  DEPS ilosa::control)

# The `ilosa sim` contract: other programs parse its JSON keys (nlohmann::json prints them in
# alphabetical order), and bad input names the option.
add_test(NAME control.ilosa_sim_json COMMAND ilosa sim --seconds 1 --json)
set_tests_properties(control.ilosa_sim_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"max_torque_rate_nm_per_s\":[0-9.e+-]+,\"max_tracking_error_m\":[0-9.e+-]+,\"nan_torques\":0,\"real_time_factor\":[0-9.e+-]+")
add_test(NAME control.ilosa_sim_rejects_bad_seconds COMMAND ilosa sim --seconds -1)
set_tests_properties(control.ilosa_sim_rejects_bad_seconds PROPERTIES PASS_REGULAR_EXPRESSION
  "--seconds must be in \\(0, 3600\\], got -1")
