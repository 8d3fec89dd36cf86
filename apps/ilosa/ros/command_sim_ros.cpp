// `ilosa sim-ros [--task unplug|push-box|wipe-board|insert-plug] [--rate 1000] [--seconds S]
// [--json]`: the simulated Panda and the task's scene behind the topics of the real controller
// (docs/ros.md). Runs until Ctrl-C / SIGTERM (or --seconds of simulated time) and then prints
// its timing: ticks, missed_deadlines, max_lateness_s, rejected_messages, rejected_commands,
// diverged, real_time_factor.
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ilosa/command_registry.hpp"
#include "ilosa/ros/stop_signals.hpp"
#include "ros/ros_runtime.hpp"
#include "ros/sim_ros_node.hpp"
#include "tasks/task_registry.hpp"

namespace ilosa::app {
namespace {

struct SimRosArgs {
  ros_bridge::SimRosOptions options;
  bool json = false;
};

void run_sim_ros(const SimRosArgs& args) {
  args.options.validate();
  tasks::task_registry().require_known(args.options.task, "--task");  // before ROS is contacted
  const std::atomic<bool>& stop = stop_requested();
  ros_bridge::RosRuntime runtime("ilosa_sim_ros");
  ros_bridge::SimRosNode node(runtime.node(), args.options);
  runtime.start_spinning();
  const ros_bridge::SimRosStats stats = node.run(stop);
  nlohmann::json out;
  out["task"] = args.options.task;
  out["rate_hz"] = args.options.rate_hz;
  out["ticks"] = stats.ticks;
  out["missed_deadlines"] = stats.missed_deadlines;
  out["max_lateness_s"] = stats.max_lateness_s;
  out["rejected_messages"] = stats.rejected_messages;
  out["rejected_commands"] = stats.rejected_commands;
  out["diverged"] = stats.diverged;
  out["simulated_s"] = stats.simulated_s;
  out["wall_s"] = stats.wall_s;
  out["real_time_factor"] = stats.wall_s > 0.0 ? stats.simulated_s / stats.wall_s : 0.0;
  if (args.json) {
    std::cout << out.dump() << std::endl;
  } else {
    std::cout << "ilosa sim-ros: " << stats.simulated_s << " s simulated in " << stats.wall_s
              << " s, " << stats.missed_deadlines << " of " << stats.ticks
              << " ticks missed their deadline (worst " << 1e3 * stats.max_lateness_s
              << " ms late), " << stats.rejected_messages << " messages and "
              << stats.rejected_commands << " commands rejected" << std::endl;
  }
}

void add_sim_ros(CLI::App& app) {
  auto args = std::make_shared<SimRosArgs>();
  CLI::App* cmd =
      app.add_subcommand("sim-ros",
                         "The simulated Panda and a task's scene behind the ROS topics of the real "
                         "Cartesian impedance controller");
  cmd->add_option("--task", args->options.task, "one of " + join_names(tasks::task_names()))
      ->capture_default_str();
  cmd->add_option("--rate", args->options.rate_hz, "Control rate (Hz)")->capture_default_str();
  cmd->add_option("--seconds", args->options.duration_s,
                  "Stop after this much simulated time (0: run until Ctrl-C)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object");
  cmd->callback([args] { run_sim_ros(*args); });
}

ILOSA_REGISTER_COMMAND(add_sim_ros);

}  // namespace
}  // namespace ilosa::app
