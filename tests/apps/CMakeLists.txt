# Command-line contracts, run against the built `ilosa` program.
add_test(NAME cli_gp_train COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gp_train_cli_test.sh $<TARGET_FILE:ilosa>)
