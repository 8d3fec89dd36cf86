# Figures (OpenCV 4 from Debian's component packages; third_party_notes/opencv.md). OpenCV is
# private: only the .cpp files here include it.
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(IlosaOpenCV 4 REQUIRED)
ilosa_add_library(viz
  SOURCES
    axes.cpp
    axes_decorations.cpp
    category_heat_map.cpp
    color.cpp
    ellipses.cpp
    figure.cpp
    grid_field.cpp
    heat_map.cpp
    line_plot.cpp
    markers.cpp
    paper_figures.cpp
    trajectories.cpp
    vector_field.cpp
    detail/canvas.cpp
  PUBLIC_DEPS ilosa::common Eigen3::Eigen
  PRIVATE_DEPS IlosaOpenCV::imgcodecs IlosaOpenCV::imgproc IlosaOpenCV::core)
# Consumers of the installed (static) library need the same imported targets.
install(FILES "${PROJECT_SOURCE_DIR}/cmake/FindIlosaOpenCV.cmake" DESTINATION lib/cmake/ilosa)
