// `ilosa replay`: runs a trained learner's §4 loop over a recorded event stream.
//   ilosa replay --model MODEL.json --events EVENTS.csv --out OUT.csv [--save MODEL2.json]
// EVENTS.csv columns t,x,y,z,ux,uy,uz,goal; OUT.csv one row per event:
// t,ax,ay,az,kx,ky,kz,var,fx,fy,fz,n_data,modified. --save writes the corrected model.
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/csv_table.hpp"
#include "ilosa/command_registry.hpp"
#include "ilosa/output_paths.hpp"
#include "learners/model_file.hpp"
#include "learners/replay.hpp"

namespace ilosa::app {
namespace {

struct ReplayArgs {
  std::string model;
  std::string events;
  std::string out;
  std::string save;
};

void run_replay(const ReplayArgs& args) {
  std::vector<FileArgument> outputs{{"--out", args.out}};
  if (!args.save.empty()) outputs.push_back({"--save", args.save});
  require_distinct_files({{"--model", args.model}, {"--events", args.events}}, outputs);
  // Both outputs are checked before either is written, so a --save that cannot be written
  // does not leave the replay's CSV behind.
  for (const auto& output : outputs) require_writable_file(output);
  auto learner = learners::load_model(args.model);
  const CsvTable events = CsvTable::read(args.events);
  const CsvTable out = learners::replay_events(*learner, events);
  out.write(args.out, 12);
  if (!args.save.empty()) learners::save_model(*learner, args.save);
  const auto& c = learner->counters();
  std::cout << "replayed " << events.rows() << " events; database " << learner->size()
            << " samples; feedback steps " << c.feedback_steps << " (modified " << c.modifications
            << ", added " << c.additions << "); data efficiency " << c.data_efficiency() << "\n";
}

void add_replay(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand("replay", "Replay an event stream through a trained learner");
  cmd->add_option("--model", args->model, "trained model (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--events", args->events, "events CSV (t,x,y,z,ux,uy,uz,goal)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output CSV")->required();
  cmd->add_option("--save", args->save, "write the corrected model here");
  cmd->callback([args] { run_replay(*args); });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_replay);

}  // namespace ilosa::app
