// `ilosa sim`: the bare simulated Panda tracking a slowly moving attractor (a circle of 10 cm
// radius in the horizontal plane, one turn per 10 s) under the Cartesian impedance controller.
// The quickest check that an installation works. With --json it prints one object whose keys
// other programs parse: real_time_factor, max_tracking_error_m, max_torque_rate_nm_per_s,
// nan_torques (keep them exactly). real_time_factor is simulated over wall-clock time;
// cpu_real_time_factor uses this thread's CPU time (what a loaded shared machine leaves alone).
#include <time.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "control/simbody_panda.hpp"
#include "ilosa/command_registry.hpp"

namespace ilosa::app {
namespace {

struct SimArgs {
  double seconds = 10.0;
  double stiffness = 600.0;
  bool json = false;
};

constexpr double kCircleRadius_m = 0.10;
constexpr double kCirclePeriod_s = 10.0;

// CPU time of this thread (s): the real-time factor a busy shared machine cannot distort.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void run_sim(const SimArgs& args) {
  require(std::isfinite(args.seconds) && args.seconds > 0.0 && args.seconds <= 3600.0,
          "--seconds must be in (0, 3600], got ", args.seconds);
  require(std::isfinite(args.stiffness) && args.stiffness > 0.0 && args.stiffness <= 5000.0,
          "--stiffness must be in (0, 5000] N/m, got ", args.stiffness);

  control::SimbodyPanda robot;
  control::ImpedanceCommand command = robot.command();
  command.stiffness.head<3>().setConstant(args.stiffness);
  robot.set_command(command);
  // The circle passes through the start point, centred one radius behind it in x.
  const Eigen::Vector3d p_start = robot.state().p_WE_m;
  const Eigen::Vector3d centre = p_start - Eigen::Vector3d(kCircleRadius_m, 0, 0);
  auto attractor = [&](double t) {
    const double phase = 2.0 * kPi * t / kCirclePeriod_s;
    return Eigen::Vector3d(centre + kCircleRadius_m *
                                        Eigen::Vector3d(std::cos(phase), std::sin(phase), 0.0));
  };
  const control::PolicyCallback policy = [&](const control::RobotState& state, control::Robot& r) {
    command.p_WD = attractor(state.time_s);
    r.set_command(command);
  };

  const long ticks = std::lround(args.seconds / robot.control_period_s());
  double max_error = 0.0;
  double max_rate = 0.0;
  long nan_torques = 0;
  control::Vector7d tau_prev = robot.controller_output().tau_d_nm;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_s();
  for (long k = 0; k < ticks; ++k) {
    robot.run_ticks(1, policy);
    const control::Vector7d& tau = robot.controller_output().tau_d_nm;
    if (!tau.allFinite() || !robot.state().tau_J_nm.allFinite()) {
      ++nan_torques;
      continue;
    }
    max_rate =
        std::max(max_rate, (tau - tau_prev).cwiseAbs().maxCoeff() / robot.control_period_s());
    tau_prev = tau;
    max_error = std::max(max_error, (robot.state().p_WE_m - robot.command().p_WD).norm());
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu_s = thread_cpu_s() - cpu_start;
  const double sim_s = static_cast<double>(ticks) * robot.control_period_s();
  const double rtf = sim_s / wall_s;
  const double final_error = (robot.state().p_WE_m - robot.command().p_WD).norm();

  if (args.json) {
    nlohmann::json out;
    out["real_time_factor"] = rtf;
    out["max_tracking_error_m"] = max_error;
    out["max_torque_rate_nm_per_s"] = max_rate;
    out["nan_torques"] = nan_torques;
    out["simulated_s"] = sim_s;
    out["wall_s"] = wall_s;
    out["cpu_s"] = cpu_s;
    out["cpu_real_time_factor"] = sim_s / cpu_s;
    out["ticks"] = ticks;
    out["stiffness_n_per_m"] = args.stiffness;
    out["final_tracking_error_m"] = final_error;
    std::cout << out.dump() << "\n";
  } else {
    std::cout << "ilosa sim: " << sim_s << " s simulated in " << wall_s << " s (" << rtf
              << "x real time, " << 1e6 * wall_s / static_cast<double>(ticks)
              << " us per 1 ms tick; " << sim_s / cpu_s << "x on CPU time)\n"
              << "  attractor: circle of radius " << kCircleRadius_m << " m, period "
              << kCirclePeriod_s << " s, stiffness " << args.stiffness << " N/m\n"
              << "  max tracking error " << 1e3 * max_error << " mm, final " << 1e3 * final_error
              << " mm\n"
              << "  max torque rate " << max_rate << " Nm/s (limit 1000), NaN torques "
              << nan_torques << "\n";
  }
}

void add_sim(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* sim = app.add_subcommand(
      "sim", "Run the simulated Panda tracking a 10 cm circle under impedance control");
  sim->add_option("--seconds", args->seconds, "Simulated time (s)")->capture_default_str();
  sim->add_option("--stiffness", args->stiffness, "Translational stiffness per axis (N/m)")
      ->capture_default_str();
  sim->add_flag("--json", args->json, "Print one JSON object instead of text");
  sim->callback([args] { run_sim(*args); });
}

ILOSA_REGISTER_COMMAND(add_sim);

}  // namespace
}  // namespace ilosa::app
