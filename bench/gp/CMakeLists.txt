ilosa_add_benchmark(gp_bench SOURCES gp_bench.cpp DEPS ilosa::gp BLAS::BLAS)
