ilosa_add_test(gp_test
  SOURCES exact_gp_test.cpp exact_gp_gradient_test.cpp exact_lml_fused_test.cpp sklearn_agreement_test.cpp training_test.cpp
    sparse_vfe_test.cpp sparse_fitc_test.cpp regressor_interface_test.cpp
    compact_gp_test.cpp
  DEPS ilosa::gp nlohmann_json::nlohmann_json)
# Counts heap allocations by interposing malloc: its own executable, and skipped under ASan.
ilosa_add_test(gp_allocation_test SOURCES predict_point_allocation_test.cpp DEPS ilosa::gp)
ilosa_add_test(gp_sparse_allocation_test SOURCES sparse_allocation_test.cpp DEPS ilosa::gp)
