// The cost of training a LASA shape's GP (issue 9): one evaluation of the training objective
// (log marginal likelihood + gradient) at N = 630 with the recipe's kernel
// const*matern32(ard)+white, and its parts, so that the per-evaluation budget is measured:
//
//   build/release/bench/lasa/lasa_bench                       (all)
//   build/release/bench/lasa/lasa_bench --benchmark_filter=Objective
//
// Data: data/lasa/Angle.csv, the recipe's subsample (samples 100, 110, …, 990 of each of the 7
// demonstrations), at a θ near Angle's optimum (the evaluations of a fit are spread over many
// θ, but the cost hardly depends on θ: it is dominated by the O(N³) LAPACK calls).
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <benchmark/benchmark.h>

#include "gp/dense_cholesky.hpp"
#include "gp/exact_lml.hpp"
#include "gp/large_buffers.hpp"
#include "kernels/kernel_registry.hpp"
#include "lasa/dynamical_system.hpp"
#include "lasa/lasa_config.hpp"
#include "lasa/shape_data.hpp"

namespace {

constexpr const char* kKernel = "const*matern32(ard)+white";

struct Problem {
  Eigen::MatrixXd X, Y;
  std::unique_ptr<ilosa::kernels::Kernel> kernel;
};

const Problem& problem() {
  static const Problem p = [] {
    Problem out;
    const auto shape =
        ilosa::lasa::load_shape(std::string(ILOSA_SOURCE_DIR) + "/data/lasa/Angle.csv", 1e-3);
    const auto set = ilosa::lasa::subsample(shape, 100, 10);
    out.X = set.X;
    out.Y = set.Y;
    out.kernel = ilosa::kernels::make_kernel(kKernel);
    out.kernel->bind_input_dimension(2);
    // log θ of (const, ℓ_x, ℓ_y, white) near Angle's optimum: c ≈ 1e-3, ℓ ≈ 0.03 m, σ² ≈ 1e-5.
    Eigen::VectorXd log_theta(4);
    log_theta << std::log(1e-3), std::log(0.03), std::log(0.02), std::log(1e-5);
    out.kernel->set_log_hyperparameters(log_theta);
    ilosa::gp::set_blas_threads(1);  // as `ilosa lasa` runs it
    ilosa::gp::retain_large_buffers();
    return out;
  }();
  return p;
}

void set_counters(benchmark::State& state, double flops) {
  state.counters["N"] = static_cast<double>(problem().X.rows());
  if (flops > 0)
    state.counters["flops"] =
        benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
}

double cube() {
  const double n = static_cast<double>(problem().X.rows());
  return n * n * n;
}

// The whole objective: what each L-BFGS evaluation costs (with the training's reused
// workspace; BM_ObjectiveReference: the kernel-interface path every kernel can take).
void BM_Objective(benchmark::State& state) {
  const auto& p = problem();
  Eigen::VectorXd gradient;
  ilosa::gp::ExactLmlWorkspace workspace;
  for (auto _ : state) {
    const double lml = ilosa::gp::exact_log_marginal_likelihood(*p.kernel, p.X, p.Y, {}, &gradient,
                                                                nullptr, &workspace);
    benchmark::DoNotOptimize(lml);
  }
  set_counters(state, cube());
}
BENCHMARK(BM_Objective)->Unit(benchmark::kMillisecond);

void BM_ObjectiveReference(benchmark::State& state) {
  const auto& p = problem();
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    const double lml =
        ilosa::gp::exact_log_marginal_likelihood_reference(*p.kernel, p.X, p.Y, {}, &gradient);
    benchmark::DoNotOptimize(lml);
  }
  set_counters(state, cube());
}
BENCHMARK(BM_ObjectiveReference)->Unit(benchmark::kMillisecond);

void BM_ObjectiveValueOnly(benchmark::State& state) {
  const auto& p = problem();
  for (auto _ : state) {
    const double lml = ilosa::gp::exact_log_marginal_likelihood(*p.kernel, p.X, p.Y, {}, nullptr);
    benchmark::DoNotOptimize(lml);
  }
  set_counters(state, cube() / 3);
}
BENCHMARK(BM_ObjectiveValueOnly)->Unit(benchmark::kMillisecond);

// The parts, in the objective's order.
void BM_KernelMatrix(benchmark::State& state) {
  const auto& p = problem();
  Eigen::MatrixXd K;
  for (auto _ : state) {
    p.kernel->gram(p.X, K);
    benchmark::DoNotOptimize(K.data());
  }
  set_counters(state, 0);
}
BENCHMARK(BM_KernelMatrix)->Unit(benchmark::kMillisecond);

void BM_Cholesky(benchmark::State& state) {
  const auto& p = problem();
  Eigen::MatrixXd K, L;
  p.kernel->gram(p.X, K);
  for (auto _ : state) {
    ilosa::gp::factorize_with_jitter(K, {}, L);
    benchmark::DoNotOptimize(L.data());
  }
  set_counters(state, cube() / 3);
}
BENCHMARK(BM_Cholesky)->Unit(benchmark::kMillisecond);

void BM_Solve(benchmark::State& state) {
  const auto& p = problem();
  Eigen::MatrixXd K, L, alpha;
  p.kernel->gram(p.X, K);
  ilosa::gp::factorize_with_jitter(K, {}, L);
  for (auto _ : state) {
    alpha = p.Y;
    ilosa::gp::cholesky_solve_in_place(L, alpha);
    benchmark::DoNotOptimize(alpha.data());
  }
  set_counters(state, 0);
}
BENCHMARK(BM_Solve)->Unit(benchmark::kMillisecond);

void BM_Inverse(benchmark::State& state) {
  const auto& p = problem();
  Eigen::MatrixXd K, L, Linv;
  p.kernel->gram(p.X, K);
  ilosa::gp::factorize_with_jitter(K, {}, L);
  const int n = static_cast<int>(L.rows());
  for (auto _ : state) {
    Linv = L;
    ilosa::gp::inverse_from_cholesky_in_place(Linv.data(), n, n);
    benchmark::DoNotOptimize(Linv.data());
  }
  set_counters(state, 2 * cube() / 3);
}
BENCHMARK(BM_Inverse)->Unit(benchmark::kMillisecond);

// The gradient's contraction Σ (ααᵀ − P K⁻¹) ∘ ∂K/∂ log θ from α and the full K⁻¹.
void BM_GradientContraction(benchmark::State& state) {
  const auto& p = problem();
  Eigen::MatrixXd K, L, alpha;
  p.kernel->gram(p.X, K);
  ilosa::gp::factorize_with_jitter(K, {}, L);
  alpha = p.Y;
  ilosa::gp::cholesky_solve_in_place(L, alpha);
  const int n = static_cast<int>(L.rows());
  ilosa::gp::inverse_from_cholesky_in_place(L.data(), n, n);
  L.triangularView<Eigen::StrictlyUpper>() = L.transpose();
  for (auto _ : state) {
    const Eigen::VectorXd g = ilosa::gp::lml_gradient_from_inverse(*p.kernel, p.X, alpha, L);
    benchmark::DoNotOptimize(g.data());
  }
  set_counters(state, 0);
}
BENCHMARK(BM_GradientContraction)->Unit(benchmark::kMillisecond);

// One shape's whole fit as `ilosa lasa` runs it (20 restarts on Arg threads): wall time per
// iteration; counters: CPU seconds, objective evaluations (in all and per start), the LML.
void BM_FitShape(benchmark::State& state) {
  const auto& p = problem();
  ilosa::lasa::LasaConfig config;
  config.threads = static_cast<int>(state.range(0));
  const ilosa::lasa::TrainingSet set{p.X, p.Y};
  double cpu = 0, evaluations = 0, lml = 0;
  for (auto _ : state) {
    const auto learned = ilosa::lasa::learn_dynamical_system(set, config);
    cpu += learned.fit_cpu_seconds;
    evaluations += learned.training.evaluations;
    lml = learned.training.log_marginal_likelihood;
    if (std::getenv("LASA_BENCH_STARTS")) {
      for (const auto& s : learned.training.starts.starts)
        std::fprintf(stderr, "start: %d evaluations, -LML %.10g, x %s\n", s.evaluations, s.value,
                     ilosa::kernels::format_number(s.x(1)).c_str());
    }
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["cpu_s"] = cpu / runs;
  state.counters["evaluations"] = evaluations / runs;
  state.counters["per_start"] = evaluations / runs / (config.restarts + 1);
  state.counters["lml"] = lml;
}
BENCHMARK(BM_FitShape)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
