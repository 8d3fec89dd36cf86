// Exact-GP benchmarks: the control step (mean + variance + variance gradient) at N training
// points, the training objective, and the machine's own yardsticks measured in the same run
// (memory read bandwidth, dense matrix multiply) so that the step's rate can be judged.
//
//   build/release/bench/gp/gp_bench --benchmark_filter=Step
//   bench/gp/compare_step_sklearn.py      (side by side with the authors' Python recipe)
#include <numeric>
#include <vector>

#include <benchmark/benchmark.h>

#include "gp/dense_cholesky.hpp"
#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "gp/large_buffers.hpp"
#include "kernels/kernel_registry.hpp"
#include "trajectory.hpp"

extern "C" void dgemm_(const char*, const char*, const int*, const int*, const int*, const double*,
                       const double*, const int*, const double*, const int*, const double*, double*,
                       const int*);

namespace {

constexpr const char* kStepKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.2])"
    "+white(noise=0.0001,bounds=[0.0001,0.0005])";

// One control step: mean (3 outputs), latent and noisy variance, variance gradient.
void BM_ExactGpStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  ilosa::gp::ExactGp gp;
  gp.fit(*ilosa::kernels::make_kernel(kStepKernel), X, Y);
  auto p = gp.make_point_prediction();
  // Query points walk along the path, slightly off it, as the robot does.
  std::vector<Eigen::Vector3d> queries;
  for (int i = 0; i < 64; ++i)
    queries.push_back(X.row((i * 37) % n).transpose() + Eigen::Vector3d(0.003, -0.002, 0.001));
  std::size_t q = 0;
  for (auto _ : state) {
    gp.predict_point(queries[q++ % queries.size()], p);
    benchmark::DoNotOptimize(p.variance_gradient.data());
  }
  // The step reads the stored lower triangle of K⁻¹ once (dsymv), plus X, α and workspaces.
  const double bytes = 8.0 * (0.5 * n * (n + 1.0) + n * (3 + 3 + 2 + 3));
  state.counters["bytes_per_step"] = bytes;
  state.counters["read_rate"] = benchmark::Counter(
      bytes, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1024);
}
BENCHMARK(BM_ExactGpStep)->Arg(200)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);

// Streaming read of `bytes` bytes: the machine's single-core read bandwidth from cache
// (a 16 MiB buffer, the size of K⁻¹'s lower triangle at N = 2000) and from memory (1 GiB).
void BM_MemoryReadBandwidth(benchmark::State& state) {
  const std::size_t count = static_cast<std::size_t>(state.range(0)) / sizeof(double);
  std::vector<double> buffer(count, 1.0);
  for (auto _ : state) {
    const Eigen::Map<const Eigen::ArrayXd> view(buffer.data(), static_cast<Eigen::Index>(count));
    double sum = view.sum();
    benchmark::DoNotOptimize(sum);
  }
  state.counters["read_rate"] = benchmark::Counter(static_cast<double>(count * sizeof(double)),
                                                   benchmark::Counter::kIsIterationInvariantRate,
                                                   benchmark::Counter::kIs1024);
}
BENCHMARK(BM_MemoryReadBandwidth)->Arg(16 << 20)->Arg(1 << 30)->Unit(benchmark::kMillisecond);

// Dense matrix multiply with the BLAS (OpenBLAS): the machine's GFLOP/s yardstick.
void BM_DenseMatmul(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n), B = Eigen::MatrixXd::Random(n, n), C(n, n);
  const double one = 1, zero = 0;
  for (auto _ : state) {
    dgemm_("N", "N", &n, &n, &n, &one, A.data(), &n, B.data(), &n, &zero, C.data(), &n);
    benchmark::DoNotOptimize(C.data());
  }
  state.counters["flops"] =
      benchmark::Counter(2.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DenseMatmul)->Arg(1000)->Unit(benchmark::kMillisecond);

// One training-objective evaluation: LML and its gradient (factor, inverse, trace terms).
void BM_ExactLmlWithGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  auto kernel = ilosa::kernels::make_kernel("ilosa");
  kernel->bind_input_dimension(3);
  ilosa::gp::retain_large_buffers();  // as the training entry point does
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    double lml = ilosa::gp::exact_log_marginal_likelihood(*kernel, X, Y, {}, &gradient);
    benchmark::DoNotOptimize(lml);
  }
  // Cholesky n³/3 + inverse 2n³/3: the O(n³) work the objective cannot avoid.
  state.counters["flops"] =
      benchmark::Counter(1.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ExactLmlWithGradient)->Arg(200)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_ExactGpAppend(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n + 1, X, Y);
  ilosa::gp::ExactGp base;
  base.fit(*ilosa::kernels::make_kernel(kStepKernel), X.topRows(n), Y.topRows(n));
  for (auto _ : state) {
    state.PauseTiming();
    auto gp = base.clone();
    state.ResumeTiming();
    gp->append(X.row(n).transpose(), Y.row(n).transpose());
    benchmark::DoNotOptimize(gp.get());
    state.PauseTiming();
    gp.reset();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_ExactGpAppend)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("blas", ilosa::gp::blas_description());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
