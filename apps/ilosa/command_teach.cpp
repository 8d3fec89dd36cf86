// `ilosa teach`: a live teaching session with the simulated Panda in the browser (docs/teach.md),
// and `ilosa teach --replay DIR`: the headless re-run of a recorded session, which reproduces its
// model bit for bit.
#include <signal.h>

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"
#include "learners/config_io.hpp"
#include "learners/model_file.hpp"
#include "session/recording.hpp"
#include "tasks/task_registry.hpp"
#include "teach/spacenav_input.hpp"
#include "teach/static_files.hpp"
#include "teach/teach_server.hpp"

namespace ilosa::app {
namespace {

struct TeachArgs {
  std::string task = "unplug";
  std::string config;
  std::string model;
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string token;
  std::string record;
  double speed = 1.0;
  std::string replay;
  std::string out;
  std::string web_root;
};

void run_replay(const TeachArgs& args) {
  const auto session = session::replay_recording(args.replay);
  require(session->learner() != nullptr, args.replay,
          ": the recorded session never trained a model (nothing to write)");
  const std::string out = args.out.empty() ? args.replay + "/replayed-model.json" : args.out;
  learners::save_model(*session->learner(), out);
  std::cout << "ilosa teach --replay: " << session->tick() << " ticks (" << session->view().time_s
            << " s), " << session->learner()->size() << " points, model written to " << out << "\n";
  const std::string recorded = args.replay + "/model.json";
  if (std::filesystem::exists(recorded)) {
    std::cout << "  " << (read_file(recorded) == read_file(out) ? "identical to" : "DIFFERS from")
              << " the recorded " << recorded << "\n";
  }
}

void run_teach(const TeachArgs& args) {
  if (!args.replay.empty()) return run_replay(args);
  require(args.out.empty(), "--out goes with --replay (a live session saves with the page's save)");
  session::SessionSetup setup;
  setup.task = args.task;
  tasks::task_registry().require_known(setup.task, "--task");
  if (!args.config.empty()) setup.learner = learners::read_config_file(args.config);
  if (!args.model.empty()) {
    setup.initial_model = learners::model_to_json(*learners::load_model(args.model));
  }
  teach::ServerOptions options;
  options.host = args.host;
  options.port = args.port;
  options.token = args.token;
  options.record_dir = args.record;
  options.speed = args.speed;
  options.web_root = args.web_root.empty() ? teach::default_web_root() : args.web_root;

  // Ctrl-C and SIGTERM are taken by this thread with sigwait, so every other thread (server,
  // loop) inherits the mask and none is interrupted half-way through a write.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  teach::TeachServer server(session::make_simulated_session(setup), setup, options);
  server.start();
  std::string spacenav_message;
  const teach::SpacenavInput spacenav(server, spacenav_message);
  std::cout << "ilosa teach: " << spacenav_message << std::endl;
  std::cout << "ilosa teach: task " << setup.task << ", open " << server.url() << "  (Ctrl-C stops)"
            << std::endl;
  int signal_number = 0;
  sigwait(&signals, &signal_number);
  std::cout << "ilosa teach: stopping" << std::endl;
  server.stop();
  if (!args.record.empty())
    std::cout << "ilosa teach: recording written to " << args.record << std::endl;
}

void add_teach(CLI::App& app) {
  auto args = std::make_shared<TeachArgs>();
  CLI::App* cmd = app.add_subcommand(
      "teach", "Teach the simulated Panda yourself in the browser, or replay a recorded session");
  cmd->add_option("--task", args->task, "one of " + join_names(tasks::task_names()))
      ->capture_default_str();
  cmd->add_option("--config", args->config, "learner configuration (YAML or JSON)");
  cmd->add_option("--model", args->model, "start from this saved model (trained)");
  cmd->add_option("--host", args->host, "address to listen on (not loopback: needs --token)")
      ->capture_default_str();
  cmd->add_option("--port", args->port, "port to listen on (0: any free port)")
      ->capture_default_str();
  cmd->add_option("--token", args->token, "secret every request must carry");
  cmd->add_option("--record", args->record, "write the event log and the final model here");
  cmd->add_option("--speed", args->speed, "simulated seconds per second, in (0, 10]")
      ->capture_default_str();
  cmd->add_option("--replay", args->replay, "re-run a recorded session (headless)");
  cmd->add_option("--out", args->out, "with --replay: the model file to write");
  cmd->add_option("--web-root", args->web_root, "the page's folder (default: the source's web/)");
  cmd->callback([args] { run_teach(*args); });
}

ILOSA_REGISTER_COMMAND(add_teach);

}  // namespace
}  // namespace ilosa::app
