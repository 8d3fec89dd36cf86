// `ilosa train`: demonstrations → a trained ILoSA learner model (JSON).
//   ilosa train --demo FILE.csv [--demo FILE2.csv …] --out MODEL.json [--config CFG]
//               [--preset reference]
// Demo CSV columns t,x,y,z,qw,qx,qy,qz,gripper (SI units; optional q1…qJ for the null-space
// GP). The model keeps the configuration (and so the preset) it was trained with.
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ilosa/command_registry.hpp"
#include "ilosa/output_paths.hpp"
#include "learners/config_io.hpp"
#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/model_file.hpp"

namespace ilosa::app {
namespace {

struct TrainArgs {
  std::vector<std::string> demos;
  std::string out;
  std::string config;
  std::string preset = "default";
};

void run_train(const TrainArgs& args) {
  std::vector<FileArgument> inputs;
  for (const auto& demo : args.demos) inputs.push_back({"--demo", demo});
  if (!args.config.empty()) inputs.push_back({"--config", args.config});
  require_distinct_files(inputs, {{"--out", args.out}});
  require_writable_file({"--out", args.out});
  learners::learner_preset_registry().require_known(args.preset, "--preset");
  learners::LearnerConfig config = learners::learner_preset(args.preset);
  if (!args.config.empty()) config = learners::read_config_file(args.config, config);
  config.validate();
  std::vector<learners::Demonstration> demos;
  for (const auto& path : args.demos) demos.push_back(learners::read_demonstration_csv(path));
  const auto data = learners::build_training_set(demos, config.resampling_step);
  learners::IlosaLearner learner(config);
  const auto summary = learner.train(data);
  learners::save_model(learner, args.out);
  std::cout << "trained on " << learner.size() << " samples from " << demos.size()
            << " demonstration(s); " << summary.message << "\n"
            << "attractor kernel: " << learner.attractor_kernel().to_string() << "\n"
            << "stabiliser gain: " << learner.stabilizer_gain() << "\n"
            << "null-space GP: " << (learner.has_nullspace() ? "yes" : "no") << "\n"
            << "model: " << args.out << "\n";
}

void add_train(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand("train", "Train an ILoSA learner from demonstrations");
  cmd->add_option("--demo", args->demos, "demonstration CSV (t,x,y,z,qw,qx,qy,qz,gripper)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "model file to write (JSON)")->required();
  cmd->add_option("--config", args->config, "learner configuration (YAML or JSON) over the preset")
      ->check(CLI::ExistingFile);
  cmd->add_option("--preset", args->preset,
                  "configuration preset, one of " + learners::learner_preset_names())
      ->capture_default_str();
  cmd->callback([args] { run_train(*args); });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_train);

}  // namespace ilosa::app
