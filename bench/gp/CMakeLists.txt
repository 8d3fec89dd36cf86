ilosa_add_benchmark(gp_bench SOURCES gp_bench.cpp DEPS ilosa::gp BLAS::BLAS)
ilosa_add_benchmark(sparse_bench SOURCES sparse_bench.cpp DEPS ilosa::gp)
ilosa_add_benchmark(sparse_vfe_parts_bench SOURCES sparse_vfe_parts_bench.cpp DEPS ilosa::gp)
ilosa_add_benchmark(kernel_contraction_bench SOURCES kernel_contraction_bench.cpp DEPS ilosa::gp)
