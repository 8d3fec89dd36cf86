// Sparse-GP benchmarks (issue 8), side by side with the exact GP of gp_bench.cpp: on the 3-D
// benchmark trajectory with N = 100 000 points and M = 256 inducing inputs (subsampled along
// the path), one training-objective evaluation (fit + bound + gradient), one control step
// (mean, variance, variance gradient), one append; and the accuracy against the exact GP on a
// 5 000-point subset. Peak resident memory is reported as a counter.
//
//   build/release/bench/gp/sparse_bench
#include <chrono>
#include <cmath>
#include <vector>

#include <sys/resource.h>

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>

#include "gp/dense_cholesky.hpp"
#include "gp/exact_gp.hpp"
#include "gp/large_buffers.hpp"
#include "gp/regressor_registry.hpp"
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

ilosa::gp::SparseVfeOptions options(int m, int threads = 1) {
  // One BLAS thread: a control step's M × M product is far too small to split, and the data
  // passes split the work over their own `threads` (each calling the single-threaded BLAS).
  ilosa::gp::set_blas_threads(1);
  ilosa::gp::SparseVfeOptions o;
  o.inducing = m;
  o.threads = threads;
  o.selection = "subsample";
  return o;
}

// One evaluation of the training objective: fit at θ, the bound and its θ-gradient, with
// range(2) threads for the data passes.
void BM_SparseVfeObjective(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  ilosa::gp::retain_large_buffers();
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  const auto kernel = ilosa::kernels::make_kernel(kKernel);
  ilosa::gp::SparseVfe gp(options(m));
  gp.fit(*kernel, X, Y);
  ilosa::gp::SparseVfeOptions fixed = options(m, threads);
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
BENCHMARK(BM_SparseVfeObjective)
    ->ArgsProduct({{100000}, {256}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

// Fit alone (the part of the objective without the gradient), range(2) threads.
void BM_SparseVfeFit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  const auto kernel = ilosa::kernels::make_kernel(kKernel);
  ilosa::gp::SparseVfe gp(options(m, static_cast<int>(state.range(2))));
  for (auto _ : state) {
    gp.fit(*kernel, X, Y);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SparseVfeFit)
    ->ArgsProduct({{100000}, {256}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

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
BENCHMARK(BM_SparseVfeAppend)
    ->Args({100000, 256})
    ->Args({100000, 128})
    ->Args({100000, 64})
    ->Unit(benchmark::kMicrosecond);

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

// --- every regressor side by side (issue 8) --------------------------------------------------
// ~50 neighbours per point at N = 100 000 on the 0.8 m path: support radius ≈ 25 point spacings.
constexpr const char* kCompactKernel100k =
    "const(value=0.0005,bounds=[0.0001,0.04])*wendland(ard,length_scale=0.0002,bounds=[1e-5,1])"
    "+white(noise=0.0001,bounds=[0.0001,0.0005])";

std::unique_ptr<ilosa::gp::Regressor> regressor(int which, int m) {
  ilosa::gp::set_blas_threads(1);
  ilosa::gp::RegressorOptions o;
  o.sparse.inducing = m;
  static const char* names[] = {"exact", "sparse-vfe", "sparse-fitc", "compact"};
  return ilosa::gp::make_regressor(names[which], o);
}

// Fit (the factorisation) of regressor `which` (0 exact, 1 vfe, 2 fitc, 3 compact) at N; the
// compact one uses kCompactKernel100k scaled to keep ~50 neighbours at every N.
void BM_Fit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), which = static_cast<int>(state.range(1));
  ilosa::gp::retain_large_buffers();
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  std::unique_ptr<ilosa::kernels::Kernel> kernel = ilosa::kernels::make_kernel(kKernel);
  if (which == 3) {
    kernel = ilosa::kernels::make_kernel(kCompactKernel100k);
    kernel->bind_input_dimension(3);
    Eigen::VectorXd theta = kernel->log_hyperparameters();
    theta(1) += std::log(100000.0 / n);  // wendland.length_scale[0..2] follow the spacing
    theta(2) += std::log(100000.0 / n);
    theta(3) += std::log(100000.0 / n);
    kernel->set_log_hyperparameters(theta);
  }
  auto gp = regressor(which, 256);
  for (auto _ : state) {
    gp->fit(*kernel, X, Y);
    benchmark::ClobberMemory();
  }
  auto p = gp->make_point_prediction();
  const Eigen::Vector3d x = X.row(n / 3).transpose() + Eigen::Vector3d(1e-5, -1e-5, 0);
  const auto start = std::chrono::steady_clock::now();
  const int steps = 2000;
  for (int i = 0; i < steps; ++i) gp->predict_point(x, p);
  state.counters["step_us"] =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
      steps;
  if (auto* c = dynamic_cast<ilosa::gp::CompactGp*>(gp.get())) {
    state.counters["nnz_per_row"] = 2.0 * static_cast<double>(c->kernel_nonzeros()) / n - 1;
    state.counters["factor_nnz"] = static_cast<double>(c->factor_nonzeros());
  }
  state.counters["peak_memory_bytes"] = peak_memory_bytes();
}
BENCHMARK(BM_Fit)
    ->ArgsProduct({{1000, 2000, 5000}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_Fit)
    ->ArgsProduct({{10000, 30000, 100000}, {1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// One control step of the compact regressor at N = 100 000 (~65 stored entries per row of K):
// neighbour query, mean, local variance and its gradient; CPU time per step.
void BM_CompactStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  auto gp = regressor(3, 0);
  gp->fit(*ilosa::kernels::make_kernel(kCompactKernel100k), X, Y);
  auto p = gp->make_point_prediction();
  std::vector<Eigen::Vector3d> queries;
  for (int i = 0; i < 64; ++i)
    queries.push_back(X.row((i * 1237) % n).transpose() + Eigen::Vector3d(3e-5, -2e-5, 1e-5));
  std::size_t q = 0;
  for (auto _ : state) {
    gp->predict_point(queries[q++ % queries.size()], p);
    benchmark::DoNotOptimize(p.variance_gradient.data());
  }
}
BENCHMARK(BM_CompactStep)->Arg(100000)->Unit(benchmark::kMicrosecond);

// FITC objective + gradient at N = 100 000, M = 256 (as BM_SparseVfeObjective).
void BM_SparseFitcObjective(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  Eigen::MatrixXd X, Y;
  ilosa::bench::benchmark_trajectory(n, X, Y);
  const auto kernel = ilosa::kernels::make_kernel(kKernel);
  auto gp = regressor(2, m);
  for (auto _ : state) {
    gp->fit(*kernel, X, Y);
    double evidence = gp->log_marginal_likelihood();
    Eigen::VectorXd gradient = gp->log_marginal_likelihood_gradient();
    benchmark::DoNotOptimize(evidence);
    benchmark::DoNotOptimize(gradient.data());
  }
}
BENCHMARK(BM_SparseFitcObjective)
    ->Args({100000, 256})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// Accuracy against the exact GP on the 5 000-point subset, for each variant: RMS difference of
// the attractor mean over on-path queries relative to Δ_lim = 0.04 m, and the maximum latent
// variance error along the furrow (queries on the path, between samples) and across it
// (queries 2 mm off the path, perpendicular to it).
void BM_AccuracyVsExact(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  Eigen::MatrixXd X_all, Y_all;
  ilosa::bench::benchmark_trajectory(100000, X_all, Y_all);
  const Eigen::Index n = 5000;
  Eigen::MatrixXd X(n, 3), Y(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    X.row(i) = X_all.row(20 * i);
    Y.row(i) = Y_all.row(20 * i);
  }
  // The compact variant is compared with the exact GP of its own (Wendland) kernel.
  const char* spec = which == 3 ? "const(value=0.0005,bounds=[0.0001,0.04])*wendland(ard,"
                                  "length_scale=0.004,bounds=[1e-5,1])+white(noise=0.0001,"
                                  "bounds=[0.0001,0.0005])"
                                : kKernel;
  const auto kernel = ilosa::kernels::make_kernel(spec);
  ilosa::gp::ExactGp exact;
  exact.fit(*kernel, X, Y);
  auto gp = regressor(which, 256);
  for (auto _ : state) {
    gp->fit(*kernel, X, Y);
    benchmark::ClobberMemory();
  }
  Eigen::MatrixXd along(500, 3), across(500, 3);
  for (Eigen::Index i = 0; i < 500; ++i) {
    const Eigen::Index j = 200 * i + 10;  // halfway between two subset samples
    along.row(i) = X_all.row(j);
    const Eigen::RowVector3d tangent = (X_all.row(j + 1) - X_all.row(j - 1)).normalized();
    const Eigen::RowVector3d normal = tangent.cross(Eigen::RowVector3d::UnitZ()).normalized();
    across.row(i) = X_all.row(j) + 0.002 * normal;
  }
  ilosa::gp::BatchPrediction pa, pe, qa, qe;
  gp->predict(along, pa, false);
  exact.predict(along, pe, false);
  gp->predict(across, qa, false);
  exact.predict(across, qe, false);
  const double rms = std::sqrt((pa.mean - pe.mean).rowwise().squaredNorm().mean());
  state.counters["mean_rms_over_delta_lim"] = rms / 0.04;
  state.counters["var_err_along"] = (pa.latent_variance - pe.latent_variance).cwiseAbs().maxCoeff();
  state.counters["var_err_across"] =
      (qa.latent_variance - qe.latent_variance).cwiseAbs().maxCoeff();
  state.counters["var_across_exact"] = qe.latent_variance.maxCoeff();
}
BENCHMARK(BM_AccuracyVsExact)->DenseRange(1, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
