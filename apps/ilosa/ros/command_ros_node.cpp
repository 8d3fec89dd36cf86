// `ilosa ros-node [--model M.json] [--config CFG] [--rate 100] [--record DIR] [--task T]
// [--stale-timeout S] [--ellipsoid]`: the teaching session's core on the ROS topics of the
// authors' controllers (docs/ros.md): the robot's state from /cartesian_pose and /joint_states,
// commands to /equilibrium_pose, /stiffness and /equilibrium_configuration, corrections from
// /spacenav/offset and the buttons of /spacenav/joy, session commands from `ilosa ros-ctl` on
// /ilosa/command. Runs until Ctrl-C / SIGTERM, then sends a hold at the last pose and prints a
// summary (one JSON object with --json).
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"
#include "ilosa/ros/stop_signals.hpp"
#include "learners/config_io.hpp"
#include "learners/model_file.hpp"
#include "ros/ros_command_source.hpp"
#include "ros/ros_robot_link.hpp"
#include "ros/ros_runtime.hpp"
#include "ros/ros_teleop_source.hpp"
#include "session/recording.hpp"
#include "tasks/task_registry.hpp"
#include "transport/remote_session.hpp"

namespace ilosa::app {
namespace {

struct RosNodeArgs {
  std::string model;
  std::string config;
  std::string record;
  std::string task = "unplug";
  transport::RemoteSessionOptions options;
  bool ellipsoid = false;
  bool json = false;
};

nlohmann::json read_model_document(const std::string& path) {
  std::ifstream in(path);
  require(in.good(), "--model: cannot read '", path, "'");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(detail::concat("--model: '", path, "' is not JSON: ", e.what()));
  }
  learners::model_from_json(document);  // a model that does not load fails here, named
  return document;
}

void run_ros_node(const RosNodeArgs& args) {
  args.options.validate();
  session::SessionSetup setup;
  setup.task = args.task;
  tasks::task_registry().require_known(setup.task, "--task");
  if (!args.config.empty()) setup.learner = learners::read_config_file(args.config);
  if (!args.model.empty()) setup.initial_model = read_model_document(args.model);
  setup.external_robot = true;
  setup.policy_period_s = 1.0 / args.options.rate_hz;
  std::unique_ptr<session::TeachingSession> session = session::make_external_session(setup);
  if (!args.record.empty()) session::write_recording_setup(args.record, setup);

  const std::atomic<bool>& stop = stop_requested();
  ros_bridge::RosRuntime runtime("ilosa_ros_node");
  ros_bridge::RosRobotLink link(runtime.node(), args.ellipsoid);
  ros_bridge::RosTeleopSource teleop(runtime.node());
  ros_bridge::RosCommandSource commands(runtime.node());
  transport::RemoteSessionOptions options = args.options;
  options.record_dir = args.record;
  transport::RemoteSession front(
      *session, link, &teleop, &commands, options,
      [](const std::string& line) { std::cerr << "ilosa ros-node: " << line << std::endl; });
  runtime.start_spinning();
  const transport::RemoteSessionStats stats = front.run(stop);

  nlohmann::json out;
  out["ticks"] = stats.ticks;
  out["commands"] = stats.commands;
  out["refused_commands"] = stats.refused_commands;
  out["guarded_commands"] = stats.guarded_commands;
  out["stale_pauses"] = stats.stale_pauses;
  out["max_tick_s"] = stats.max_tick_s;
  out["mean_tick_s"] =
      stats.ticks > 0 ? stats.total_tick_s / static_cast<double>(stats.ticks) : 0.0;
  out["rejected_messages"] = link.rejected_messages() + teleop.rejected_messages();
  out["phase"] = session::phase_name(session->phase());
  if (args.json) {
    std::cout << out.dump() << std::endl;
  } else {
    std::cout << "ilosa ros-node: " << stats.ticks << " ticks, " << stats.commands << " commands ("
              << stats.refused_commands << " refused), " << out["rejected_messages"]
              << " invalid messages dropped, " << stats.guarded_commands
              << " robot commands withheld, " << stats.stale_pauses
              << " runs paused on a stale state; ended in phase " << out["phase"] << std::endl;
  }
}

void add_ros_node(CLI::App& app) {
  auto args = std::make_shared<RosNodeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "ros-node", "The teaching session on the ROS topics of the Panda's impedance controller");
  cmd->add_option("--model", args->model, "Start trained from this model file");
  cmd->add_option("--config", args->config, "Learner config (YAML or JSON)");
  cmd->add_option("--rate", args->options.rate_hz, "The learner's rate (Hz)")
      ->capture_default_str();
  cmd->add_option("--record", args->record,
                  "Record the session here (replayable with ilosa teach --replay)");
  cmd->add_option("--task", args->task,
                  "The task named in the recording, one of " + join_names(tasks::task_names()))
      ->capture_default_str();
  cmd->add_option("--stale-timeout", args->options.guard.stale_timeout_s,
                  "A robot state older than this stops the policy (s)")
      ->capture_default_str();
  cmd->add_flag("--ellipsoid", args->ellipsoid, "Publish /stiffness_ellipsoid for RViz");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object");
  cmd->callback([args] { run_ros_node(*args); });
}

ILOSA_REGISTER_COMMAND(add_ros_node);

}  // namespace
}  // namespace ilosa::app
