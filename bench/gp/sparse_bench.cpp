// Sparse-GP benchmarks (issue 8), side by side with the exact GP of gp_bench.cpp: on the 3-D
// benchmark trajectory with N = 100 000 points and M = 256 inducing inputs (subsampled along
// the path), one training-objective evaluation (fit + bound + gradient), one control step
// (mean, variance, variance gradient), one append; and the accuracy against the exact GP on a
// 5 000-point subset. Peak resident memory is reported as a counter.
//
//   build/release/bench/gp/sparse_bench
#include <vector>

#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include "gp/dense_cholesky.hpp"
#include "gp/exact_gp.hpp"
#include "gp/large_buffers.hpp"
#include "gp/sparse_vfe.hpp"
#include "kernels/kernel_registry.hpp"
#include "trajectory.hpp"

namespace {

// The kernel of gp_bench.cpp's control-step benchmark.
constexpr const char* kKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.2])"
    "+white(noise=0.0001,bounds=[0.0001,0.0005])";

double peak_memory_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

ilosa::gp::SparseVfeOptions options(int m) {
  // One BLAS thread: a control step's M × M product is far too small to split, and the machine
  // is shared.
  ilosa::gp::set_blas_threads(1);
  ilosa::gp::SparseVfeOptions o;
  o.inducing = m;
  o.selection = "subsample";
  return o;
}

// One evaluation of the training objective: fit at θ, the bound and its θ-gradient.
void BM_SparseVfeObjective(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  ilosa::gp::retain_large_buffers();
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  const auto kernel = ilosa::kernels::make_kernel(kKernel);
  ilosa::gp::SparseVfe gp(options(m));
  gp.fit(*kernel, X, Y);
  ilosa::gp::SparseVfeOptions fixed = options(m);
  fixed.inducing_inputs = gp.inducing_inputs();
  ilosa::gp::SparseVfe trial(fixed);
  for (auto _ : state) {
    trial.fit(*kernel, X, Y);
    double bound = trial.log_marginal_likelihood();
    Eigen::VectorXd gradient = trial.log_marginal_likelihood_gradient();
    benchmark::DoNotOptimize(bound);
    benchmark::DoNotOptimize(gradient.data());
  }
  state.counters["peak_memory_bytes"] = peak_memory_bytes();
}
BENCHMARK(BM_SparseVfeObjective)->Args({100000, 256})->Unit(benchmark::kMillisecond)->Iterations(3);

// Fit alone (the part of the objective without the gradient).
void BM_SparseVfeFit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  const auto kernel = ilosa::kernels::make_kernel(kKernel);
  ilosa::gp::SparseVfe gp(options(m));
  for (auto _ : state) {
    gp.fit(*kernel, X, Y);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SparseVfeFit)->Args({100000, 256})->Unit(benchmark::kMillisecond)->Iterations(3);

// One control step: mean (3 outputs), latent and noisy variance, variance gradient.
void BM_SparseVfeStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  ilosa::gp::SparseVfe gp(options(m));
  gp.fit(*ilosa::kernels::make_kernel(kKernel), X, Y);
  auto p = gp.make_point_prediction();
  std::vector<Eigen::Vector3d> queries;
  for (int i = 0; i < 64; ++i)
    queries.push_back(X.row((i * 1237) % n).transpose() + Eigen::Vector3d(0.003, -0.002, 0.001));
  std::size_t q = 0;
  for (auto _ : state) {
    gp.predict_point(queries[q++ % queries.size()], p);
    benchmark::DoNotOptimize(p.variance_gradient.data());
  }
  state.counters["peak_memory_bytes"] = peak_memory_bytes();
}
BENCHMARK(BM_SparseVfeStep)->Args({100000, 256})->Unit(benchmark::kMicrosecond);

// One append (a new demonstration sample near the path).
void BM_SparseVfeAppend(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  ilosa::gp::SparseVfe gp(options(m));
  gp.fit(*ilosa::kernels::make_kernel(kKernel), X, Y);
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Index row = static_cast<Eigen::Index>((i++ * 7919) % static_cast<std::size_t>(n));
    const Eigen::Vector3d x = X.row(row).transpose() + Eigen::Vector3d(0.002, 0.001, -0.001);
    const Eigen::Vector3d y = Y.row(row).transpose();
    gp.append(x, y);
  }
  state.counters["n_after"] = static_cast<double>(gp.size());
}
BENCHMARK(BM_SparseVfeAppend)->Args({100000, 256})->Unit(benchmark::kMicrosecond);

// Accuracy against the exact GP on a 5 000-point subset (every 20th point of the N = 100 000
// trajectory), at off-path query points; reported as counters (the time is the sparse fit).
void BM_SparseVfeAccuracyVsExact(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  Eigen::MatrixXd X_all, Y_all;
  ilosa::bench::benchmark_trajectory(100000, X_all, Y_all);
  const Eigen::Index n = 5000;
  Eigen::MatrixXd X(n, 3), Y(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    X.row(i) = X_all.row(20 * i);
    Y.row(i) = Y_all.row(20 * i);
  }
  const auto kernel = ilosa::kernels::make_kernel(kKernel);
  ilosa::gp::ExactGp exact;
  exact.fit(*kernel, X, Y);
  ilosa::gp::SparseVfe gp(options(m));
  for (auto _ : state) {
    gp.fit(*kernel, X, Y);
    benchmark::ClobberMemory();
  }
  Eigen::MatrixXd X_star(500, 3);
  for (Eigen::Index i = 0; i < 500; ++i)
    X_star.row(i) = X.row(i * 10) + Eigen::RowVector3d(0.004, -0.003, 0.002);
  ilosa::gp::BatchPrediction ps, pe;
  gp.predict(X_star, ps, true);
  exact.predict(X_star, pe, true);
  state.counters["max_mean_error"] = (ps.mean - pe.mean).cwiseAbs().maxCoeff();
  state.counters["max_mean_abs"] = pe.mean.cwiseAbs().maxCoeff();
  state.counters["max_variance_error"] =
      (ps.latent_variance - pe.latent_variance).cwiseAbs().maxCoeff();
  state.counters["max_variance"] = pe.latent_variance.maxCoeff();
  state.counters["lml_exact"] = exact.log_marginal_likelihood();
  state.counters["bound_sparse"] = gp.log_marginal_likelihood();
}
BENCHMARK(BM_SparseVfeAccuracyVsExact)->Arg(256)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
