// `ilosa view --run RUN_DIR [--port 8080]`: plays back one run of `ilosa run` / `ilosa paper`
// (its metrics.json, timeseries.csv and model.json) in the teaching page, with a time slider,
// play / pause and speed, and the saved model's field under the TCP (docs/teach.md). Serves on
// 127.0.0.1 until Ctrl-C. A folder that is not a complete run is refused (exit 2) naming the file.
#include <signal.h>

#include <iostream>

#include <CLI/CLI.hpp>

#include "ilosa/command_registry.hpp"
#include "teach/run_playback.hpp"
#include "teach/static_files.hpp"
#include "teach/teach_server.hpp"
#include "teach/view_server.hpp"

namespace ilosa::app {
namespace {

struct ViewArgs {
  std::string run;
  int port = 8080;
  std::string web_root;
};

void run_view(const ViewArgs& args) {
  teach::ServerOptions checked;  // the same checks of the port and the page's folder as teach
  checked.port = args.port;
  checked.web_root = args.web_root.empty() ? teach::default_web_root() : args.web_root;
  checked.validate();
  auto run = std::make_unique<teach::RunPlayback>(args.run);
  const nlohmann::json summary = run->summary();

  sigset_t signals;  // taken by this thread only, as `ilosa teach` does
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  teach::ViewServer server(std::move(run), checked.web_root, args.port);
  server.start();
  std::cout << "ilosa view: run " << summary["run"].get<std::string>() << " (task "
            << summary["task"].get<std::string>() << ", " << summary["rows"] << " ticks), open "
            << server.url() << "  (Ctrl-C stops)" << std::endl;
  int signal_number = 0;
  sigwait(&signals, &signal_number);
  server.stop();
}

void add_view(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd =
      app.add_subcommand("view", "Play back a run of `ilosa run` / `ilosa paper` in the browser");
  cmd->add_option("--run", args->run, "the run's folder (metrics.json, timeseries.csv, model.json)")
      ->required();
  cmd->add_option("--port", args->port, "port to listen on (0: any free port)")
      ->capture_default_str();
  cmd->add_option("--web-root", args->web_root, "the page's folder (default: the source's web/)");
  cmd->callback([args] { run_view(*args); });
}

ILOSA_REGISTER_COMMAND(add_view);

}  // namespace
}  // namespace ilosa::app
