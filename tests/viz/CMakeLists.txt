ilosa_add_test(viz_test
  SOURCES figure_test.cpp color_test.cpp vector_field_test.cpp heat_map_test.cpp
    category_heat_map_test.cpp
    plots_test.cpp paper_figures_test.cpp
  DEPS ilosa::viz)
# The `ilosa field` command: a PNG from a trained model, bad --plane/--range rejected by name.
add_test(NAME viz_field_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/field_cli_test.sh $<TARGET_FILE:ilosa>)
