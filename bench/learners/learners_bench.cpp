// Learner benchmarks at N = 1000 database samples (the issue's budget: ≤ 150 µs each):
//   BM_Command        command(): attractor + stiffness GP (one 6-output exact GP), null-space
//                     GP (7 joints), stabiliser, force split, Eq. 7, slerp.
//   BM_Correct/<rule> correct() after command() at the same x (the control loop's order), on
//                     the path where the GP is certain, so existing targets are changed.
//
//   BM_CommandWith/<regressor>, BM_CorrectWith/<regressor>
//                     the same with config.regressor = sparse-vfe, sparse-fitc (M = 256) or
//                     compact (a Wendland kernel of support 0.15 m), kernel-scaled rule.
//
//   build/release/bench/learners/learners_bench
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"

namespace {

using namespace ilosa::learners;

constexpr const char* kKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=[0.05,0.05,0.05],"
    "bounds=[0.025,0.2])+white(noise=0.0001,bounds=[0.0001,0.0005])";

// A demonstration of n samples on a slowly drifting spiral (no repeated points), 7 joints.
Demonstration spiral(int n) {
  Demonstration d;
  d.time_s.resize(n);
  d.positions_m.resize(n, 3);
  d.orientations.resize(n, 4);
  d.gripper_width_m.setConstant(n, 0.04);
  d.joints_rad.resize(n, 7);
  for (int i = 0; i < n; ++i) {
    const double s = 0.02 * i;
    d.time_s(i) = 0.1 * i;
    d.positions_m.row(i) << 0.5 + 0.15 * std::cos(s), 0.15 * std::sin(s), 0.2 + 0.0003 * i;
    d.orientations.row(i) << std::cos(0.1 * s), 0, 0, std::sin(0.1 * s);
    for (int j = 0; j < 7; ++j) d.joints_rad(i, j) = 0.2 * std::sin(s + j);
  }
  return d;
}

constexpr const char* kWendlandKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*wendland(ard,length_scale=[0.15,0.15,0.15],"
    "bounds=[0.05,0.4])+white(noise=0.0001,bounds=[0.0001,0.0005])";

IlosaLearner& learner_for(const std::string& rule, const std::string& regressor = "exact") {
  static std::map<std::string, std::unique_ptr<IlosaLearner>> cache;
  auto& slot = cache[rule + "@" + regressor];
  if (!slot) {
    LearnerConfig config;
    config.attractor_kernel = regressor == "compact" ? kWendlandKernel : kKernel;
    if (regressor == "compact") config.nullspace_kernel = kWendlandKernel;
    config.regressor = regressor;
    config.inducing = 256;
    config.optimizer = "none";  // the benchmark times the control loop, not training
    config.update_rule = rule.substr(0, rule.find('/'));  // "<rule>[/<instance>]"
    slot = std::make_unique<IlosaLearner>(config);
    slot->train(build_training_set({spiral(1000)}, 2));
  }
  return *slot;
}

std::vector<Eigen::Vector3d> queries() {
  const Demonstration d = spiral(1000);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 64; ++i)
    out.push_back(d.positions_m.row((i * 37) % 1000).transpose() +
                  Eigen::Vector3d(0.002, -0.001, 0.001));
  return out;
}

void BM_CommandWith(benchmark::State& state, const std::string& regressor) {
  IlosaLearner& learner = learner_for("kernel-scaled", regressor);
  Command command = learner.make_command();
  const auto xs = queries();
  std::size_t q = 0;
  for (auto _ : state) {
    learner.command(xs[q++ % xs.size()], Eigen::Vector4d(1, 0, 0, 0), command);
    benchmark::DoNotOptimize(command.stiffness_n_per_m.data());
  }
  state.counters["N"] = static_cast<double>(learner.size());
}
void BM_Command(benchmark::State& state) { BM_CommandWith(state, "exact"); }
BENCHMARK(BM_Command)->Unit(benchmark::kMicrosecond);

void BM_CorrectWith(benchmark::State& state, const std::string& rule,
                    const std::string& regressor) {
  IlosaLearner& learner = learner_for(rule, regressor);
  Command command = learner.make_command();
  const auto xs = queries();
  std::size_t q = 0;
  long added = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& x = xs[q++ % xs.size()];
    state.PauseTiming();
    learner.command(x, Eigen::Vector4d(1, 0, 0, 0), command);
    state.ResumeTiming();
    // Small inputs whose sign alternates between visits of the same point, so that the targets
    // stay bounded (with 64 points, alternating per call would push each point the same way
    // every time until its targets saturate, which BM_CorrectSaturated times on purpose).
    const double sign = ((q / xs.size()) % 2) ? 1.0 : -1.0;
    const CorrectionResult r =
        learner.correct(x, Eigen::Vector3d(0.2 * sign, -0.1 * sign, 0.1 * sign), false);
    added += r.added_point;
  }
  state.counters["N"] = static_cast<double>(learner.size());
  state.counters["points_added"] = static_cast<double>(added);
}
void BM_Correct(benchmark::State& state, const std::string& rule) {
  BM_CorrectWith(state, rule, "exact");
}
// The worst case: every correction at a point pushes the same way, so the attractor targets
// saturate at ±Δ_lim, inputs turn into stiffness changes and clipping touches most rows (then
// the change goes through one N × N × 6 product instead of a rank-one update).
void BM_CorrectSaturated(benchmark::State& state, const std::string& rule) {
  IlosaLearner& learner = learner_for(rule + "/saturated");
  Command command = learner.make_command();
  const auto xs = queries();
  std::size_t q = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& x = xs[q++ % xs.size()];
    state.PauseTiming();
    learner.command(x, Eigen::Vector4d(1, 0, 0, 0), command);
    state.ResumeTiming();
    learner.correct(x, Eigen::Vector3d(0.9, -0.9, 0.9), false);
  }
  state.counters["N"] = static_cast<double>(learner.size());
}
BENCHMARK_CAPTURE(BM_CorrectSaturated, kernel_scaled, std::string("kernel-scaled"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CorrectSaturated, pseudo_inverse, std::string("pseudo-inverse"))
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_Correct, kernel_scaled, std::string("kernel-scaled"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Correct, pseudo_inverse, std::string("pseudo-inverse"))
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_CommandWith, sparse_vfe, std::string("sparse-vfe"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CommandWith, sparse_fitc, std::string("sparse-fitc"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CommandWith, compact, std::string("compact"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CorrectWith, sparse_vfe, std::string("kernel-scaled"),
                  std::string("sparse-vfe"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CorrectWith, sparse_fitc, std::string("kernel-scaled"),
                  std::string("sparse-fitc"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CorrectWith, compact, std::string("kernel-scaled"), std::string("compact"))
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
