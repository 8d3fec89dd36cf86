ilosa_add_test(viz_test
  SOURCES figure_test.cpp color_test.cpp vector_field_test.cpp heat_map_test.cpp
    plots_test.cpp
  DEPS ilosa::viz)
