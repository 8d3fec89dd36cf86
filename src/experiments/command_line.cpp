#include "experiments/command_line.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>

namespace ilosa::experiments {

void print_summary(const Summary& summary, std::ostream& out) {
  static const char* keys[] = {
      "success_rate", "goal_error_m",      "data_efficiency", "feedback_time_s",
      "demo_time_s",  "correction_rounds", "consistency_m",   "peak_speed_after_contact_loss_mps"};
  out << summary.experiment << ": " << summary.runs_found << " of " << summary.runs_expected
      << " runs\n";
  for (const auto& [group, g] : summary.groups) {
    out << "  " << group << " (" << g.runs << " runs" << (g.failed ? ", " : "")
        << (g.failed ? std::to_string(g.failed) + " failed" : "") << ")\n";
    for (const char* key : keys) {
      const auto it = g.metrics.find(key);
      if (it == g.metrics.end() || it->second.n == 0) continue;
      out << "    " << std::left << std::setw(36) << key << std::right << std::setprecision(4)
          << it->second.mean << " ± " << it->second.std << "  (n=" << it->second.n << ")\n";
    }
  }
}

ExperimentResult run_experiment_command(const ExperimentCommand& command, std::ostream& out,
                                        std::ostream& log) {
  const auto experiment = read_experiment(command.config, command.quick);
  RunnerOptions options;
  options.out_dir = command.out.empty() ? "out/" + experiment.name : command.out;
  options.seed = command.seed;
  options.shard = command.shard;
  options.jobs = command.jobs;
  options.resume = command.resume;
  options.progress = &log;
  const auto runs = select_runs(experiment, options);
  log << experiment.name << (command.quick ? " (quick)" : "") << ": " << runs.size()
      << " run(s) on " << command.jobs << " thread(s) into " << options.out_dir << std::endl;
  const auto start = std::chrono::steady_clock::now();
  ExperimentResult result = run_experiment(experiment, options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_summary(result.summary, out);
  out << "wall time " << std::setprecision(3) << wall << " s; summary: " << options.out_dir
      << "/summary.json\n";
  return result;
}

}  // namespace ilosa::experiments
