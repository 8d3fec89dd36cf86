// Cost of the simulated Panda's 1 kHz control tick: the full loop (real-time factor), its split
// into model, controller, dynamics and integrator bookkeeping, and the controller alone.
//
//   build/<dir>/bench/control/control_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <time.h>

#include <cmath>
#include <string>

#include "control/simbody_panda.hpp"

namespace ilosa::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The `ilosa sim` workload: the attractor moving on a 10 cm circle, policy at 100 Hz.
PolicyCallback circle_policy(SimbodyPanda& robot) {
  const Eigen::Vector3d centre = robot.state().p_WE_m - Eigen::Vector3d(0.1, 0, 0);
  return [centre](const RobotState& s, Robot& r) {
    ImpedanceCommand c = r.command();
    const double phase = 2.0 * kPi * s.time_s / 10.0;
    c.p_WD = centre + 0.1 * Eigen::Vector3d(std::cos(phase), std::sin(phase), 0.0);
    r.set_command(c);
  };
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Per-tick counters. The split is timed with the steady clock inside the tick, which a loaded
// shared machine inflates; the *_us counters rescale it so that its parts add up to the thread's
// CPU time per tick. us_per_tick and real_time_factor are on CPU time (Google Benchmark's rate
// counters), the wall-clock time is the Time column.
void report(benchmark::State& state, const SimbodyPanda& robot, long ticks, double cpu_s) {
  state.counters["us_per_tick"] = benchmark::Counter(
      static_cast<double>(ticks) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(ticks) * robot.control_period_s(), benchmark::Counter::kIsRate);
  const TickTiming& t = robot.timing();
  if (t.ticks > 0) {
    const double total = t.model_s + t.controller_s + t.dynamics_s + t.stepping_s;
    const double cpu_us_per_tick = 1e6 * cpu_s / static_cast<double>(ticks);
    auto part = [&](const char* name, double seconds) {
      state.counters[std::string(name) + "_us"] = cpu_us_per_tick * seconds / total;
    };
    part("model", t.model_s);
    part("controller", t.controller_s);
    part("dynamics", t.dynamics_s);
    part("stepping", t.stepping_s);
  }
}

void run_ticks(benchmark::State& state, SimbodyPandaOptions options, bool timing) {
  SimbodyPanda robot(options);
  const PolicyCallback policy = circle_policy(robot);
  robot.set_timing_enabled(timing);
  const long batch = 1000;  // one simulated second per iteration
  long ticks = 0;
  const double cpu0 = thread_cpu_s();
  for (auto _ : state) {
    robot.run_ticks(batch, policy);
    ticks += batch;
  }
  const double cpu_s = thread_cpu_s() - cpu0;
  benchmark::DoNotOptimize(robot.state().q_rad.data());
  report(state, robot, ticks, cpu_s);
}

void BM_TickFullController(benchmark::State& state) { run_ticks(state, {}, false); }
BENCHMARK(BM_TickFullController)->Unit(benchmark::kMillisecond);

void BM_TickFullControllerTimed(benchmark::State& state) { run_ticks(state, {}, true); }
BENCHMARK(BM_TickFullControllerTimed)->Unit(benchmark::kMillisecond);

void BM_TickCriticalInertiaDamping(benchmark::State& state) {
  SimbodyPandaOptions options;
  options.controller.damping = DampingMode::kCriticalInertia;
  run_ticks(state, options, true);
}
BENCHMARK(BM_TickCriticalInertiaDamping)->Unit(benchmark::kMillisecond);

void BM_TickSimbodyControllerModel(benchmark::State& state) {
  SimbodyPandaOptions options;
  options.controller_model = ControllerModel::kSimbody;
  run_ticks(state, options, true);
}
BENCHMARK(BM_TickSimbodyControllerModel)->Unit(benchmark::kMillisecond);

void BM_TickWithFriction(benchmark::State& state) {
  SimbodyPandaOptions options;
  options.joint_friction = true;
  run_ticks(state, options, true);
}
BENCHMARK(BM_TickWithFriction)->Unit(benchmark::kMillisecond);

// A task-like scene: a box on a table (Simbody contact), 4 substeps per tick.
void BM_TickBoxOnTable(benchmark::State& state) {
  SimbodyPandaOptions options;
  options.substeps = static_cast<int>(state.range(0));
  SimbodyPanda robot(options);
  robot.add_half_space(Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d::UnitZ(), {});
  BodySpec box;
  box.name = "box";
  box.X_WB.translation() = Eigen::Vector3d(0.6, 0.3, 0.25);
  ContactShape brick;
  brick.kind = ShapeKind::kBrick;
  brick.size_m = Eigen::Vector3d::Constant(0.05);
  box.shapes.push_back(brick);
  robot.add_body(box);
  const PolicyCallback policy = circle_policy(robot);
  robot.set_timing_enabled(true);
  long ticks = 0;
  const double cpu0 = thread_cpu_s();
  for (auto _ : state) {
    robot.run_ticks(1000, policy);
    ticks += 1000;
  }
  report(state, robot, ticks, thread_cpu_s() - cpu0);
}
BENCHMARK(BM_TickBoxOnTable)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

// Arg 0: FK, J, C q̇, g (what a tick needs); 1: and the mass matrix (computed on first use).
void BM_PandaModelUpdate(benchmark::State& state) {
  PandaModel model;
  Vector7d q = panda_parameters().q_start_rad;
  const Vector7d qd = Vector7d::Constant(0.1);
  const bool with_mass_matrix = state.range(0) != 0;
  for (auto _ : state) {
    q[0] += 1e-9;
    model.update(q, qd);
    benchmark::DoNotOptimize(model.gravity().data());
    if (with_mass_matrix) benchmark::DoNotOptimize(model.mass_matrix().data());
  }
}
BENCHMARK(BM_PandaModelUpdate)->Arg(0)->Arg(1);

void BM_ControllerCompute(benchmark::State& state) {
  CartesianImpedanceOptions options;
  options.damping = state.range(0) ? DampingMode::kCriticalInertia : DampingMode::kUnitMass;
  CartesianImpedanceController controller(options);
  PandaModel model;
  const Vector7d q = panda_parameters().q_start_rad;
  const Vector7d qd = Vector7d::Constant(0.1);
  model.update(q, qd);
  ImpedanceCommand command;
  command.p_WD = model.X_WE().translation() + Eigen::Vector3d(0.01, 0, 0);
  command.Q_WD = Eigen::Quaterniond(model.X_WE().linear());
  command.k_ns_nm_per_rad = 10.0;
  controller.reset(command);
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.compute(model, q, qd).tau_total_nm.data());
  }
}
BENCHMARK(BM_ControllerCompute)->Arg(0)->Arg(1);

}  // namespace
}  // namespace ilosa::control

BENCHMARK_MAIN();
