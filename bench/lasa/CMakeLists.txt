ilosa_add_benchmark(lasa_bench SOURCES lasa_bench.cpp DEPS ilosa::lasa ilosa::gp ilosa::kernels)
target_compile_definitions(lasa_bench PRIVATE ILOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
