// Kernel::contract_cross_gradients and Kernel::cross of composite kernels at M = 256 inducing
// points × N = 20 000 samples, in chunks of 512 samples as the sparse GPs call them (one thread).
// Large temporaries are retained as in gp's training (retain_large_buffers). Argument: which kernel
// of kSpecs. CPU time is the number to compare (the machine is shared).
//
//   build/release/bench/gp/kernel_contraction_bench
#include <benchmark/benchmark.h>

#include <memory>

#include "gp/large_buffers.hpp"
#include "kernels/kernel_registry.hpp"
#include "trajectory.hpp"

namespace {

constexpr const char* kSpecs[] = {
    // The sparse-vfe benchmark kernel.
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.2])"
    "+white(noise=0.0001,bounds=[0.0001,0.0005])",
    "const*matern32(ard,length_scale=0.1)+white(noise=0.01)",
    "(rbf(length_scale=0.1)+matern52(length_scale=0.1))*(const+white(noise=0.01))",
};

struct Problem {
  Eigen::MatrixXd X, Y, Z;
  Problem() {
    ilosa::bench::benchmark_trajectory(20000, X, Y);
    Z.resize(256, 3);
    for (Eigen::Index i = 0; i < Z.rows(); ++i) Z.row(i) = X.row(i * 78);  // along the path
  }
};

const Problem& problem() {
  static const Problem p;
  return p;
}

template <bool Contract>
void run(benchmark::State& state) {
  ilosa::gp::retain_large_buffers();  // as gp's training does: no page faults per temporary
  const Problem& p = problem();
  auto kernel = ilosa::kernels::make_kernel(kSpecs[state.range(0)]);
  kernel->bind_input_dimension(3);
  const Eigen::Index n = p.X.rows(), chunk = 512;
  Eigen::MatrixXd W = Eigen::MatrixXd::Constant(p.Z.rows(), chunk, 1e-3), K;
  Eigen::VectorXd part(kernel->num_hyperparameters());
  for (auto _ : state) {
    for (Eigen::Index start = 0; start < n; start += chunk) {
      const Eigen::Index rows = std::min(chunk, n - start);
      if (Contract) {
        kernel->contract_cross_gradients(p.Z, p.X.middleRows(start, rows), W.leftCols(rows), part);
        benchmark::DoNotOptimize(part.data());
      } else {
        kernel->cross(p.X.middleRows(start, rows), p.Z, K);
        benchmark::DoNotOptimize(K.data());
      }
    }
  }
  state.SetLabel(kSpecs[state.range(0)]);
}

void BM_ContractCrossGradients(benchmark::State& state) { run<true>(state); }
void BM_Cross(benchmark::State& state) { run<false>(state); }

BENCHMARK(BM_ContractCrossGradients)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cross)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
