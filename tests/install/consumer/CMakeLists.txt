cmake_minimum_required(VERSION 3.25)
project(ilosa_consumer LANGUAGES CXX)
find_package(ilosa 0.1 REQUIRED)
add_executable(ilosa_consumer main.cpp)
target_link_libraries(ilosa_consumer PRIVATE ilosa::gp ilosa::kernels)
target_compile_features(ilosa_consumer PRIVATE cxx_std_17)
# The user's kernel is the worked example of docs/extending.md.
target_include_directories(ilosa_consumer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/extending)
