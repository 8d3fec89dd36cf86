ilosa_add_benchmark(learners_bench SOURCES learners_bench.cpp DEPS ilosa::learners)
