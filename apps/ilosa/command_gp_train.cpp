// ilosa gp-train: trains a GP's hyper-parameters on a CSV and prints one JSON object.
//
//   ilosa gp-train --data demo.csv --inputs x,y,z --outputs dx,dy,dz --kernel ilosa
//                  [--bounds rbf.length_scale=0.01:1 ...] --optimizer nlopt-lbfgs
//                  --restarts 20 --seed 0 [--threads 2] [--jitter 1e-10]
//                  [--regressor sparse-vfe|sparse-fitc --inducing 256]
//
// Output keys (other tools parse them; extend, never rename): lml, theta (name → value),
// kernel (spec with the fitted values), seconds, evaluations, status, plus message,
// failed_evaluations, cached_evaluations, n, regressor, train_rmse, optimizer, restarts, seed,
// threads, peak_memory_bytes, and for a sparse regressor inducing (M). Bad input → message on
// stderr, exit code 2; no usable optimum → the JSON, exit code 1.
#include <cmath>
#include <iostream>
#include <thread>

#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/exact_gp.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/training.hpp"
#include "hyperopt/registry.hpp"
#include "ilosa/command_registry.hpp"
#include "kernels/kernel_registry.hpp"

namespace ilosa::app {
namespace {

struct GpTrainArguments {
  std::string data, inputs, outputs, kernel = "ilosa", optimizer = "nlopt-lbfgs";
  std::vector<std::string> bounds;
  int restarts = 20;
  int every = 1;
  std::uint64_t seed = 0;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double jitter = 1e-10;
  std::string regressor = "exact";
  long inducing = 256;
};

/// "group=lower:upper" → the kernel's set_bounds; an unknown group is an error.
void apply_bounds(kernels::Kernel& kernel, const std::string& text) {
  const auto equals = text.find('=');
  const auto colon = text.find(':', equals == std::string::npos ? 0 : equals);
  require(equals != std::string::npos && colon != std::string::npos,
          "--bounds: expected GROUP=LOWER:UPPER (e.g. rbf.length_scale=0.01:1), got '", text, "'");
  const std::string group = text.substr(0, equals);
  char* end = nullptr;
  const std::string lo_text = text.substr(equals + 1, colon - equals - 1);
  const std::string hi_text = text.substr(colon + 1);
  const double lower = std::strtod(lo_text.c_str(), &end);
  require(!lo_text.empty() && *end == '\0', "--bounds '", text, "': lower bound '", lo_text,
          "' is not a number");
  const double upper = std::strtod(hi_text.c_str(), &end);
  require(!hi_text.empty() && *end == '\0', "--bounds '", text, "': upper bound '", hi_text,
          "' is not a number");
  std::string groups;
  for (const auto& p : kernel.hyperparameters()) groups += " " + p.name;
  require(kernel.set_bounds(group, lower, upper) > 0,
          "--bounds: the kernel has no parameter group '", group, "'; its parameters are:", groups);
}

long peak_memory_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024L;  // Linux reports kilobytes
}

int run_gp_train(const GpTrainArguments& args) {
  // Every name first, before any data is read.
  gp::regressor_registry().require_known(args.regressor, "--regressor");
  hyperopt::optimizer_registry().require_known(args.optimizer, "--optimizer");
  auto kernel = kernels::make_kernel(args.kernel);
  const CsvTable table = CsvTable::read(args.data);
  require(args.every >= 1, "--every must be >= 1, got ", args.every);
  const Eigen::Index rows = (table.rows() + args.every - 1) / args.every;
  const Eigen::MatrixXd all_X = table.columns(split_list(args.inputs, "--inputs"));
  const Eigen::MatrixXd all_Y = table.columns(split_list(args.outputs, "--outputs"));
  Eigen::MatrixXd X(rows, all_X.cols()), Y(rows, all_Y.cols());
  for (Eigen::Index r = 0; r < rows; ++r) {
    X.row(r) = all_X.row(r * args.every);
    Y.row(r) = all_Y.row(r * args.every);
  }
  kernel->bind_input_dimension(static_cast<int>(X.cols()));
  for (const auto& b : args.bounds) apply_bounds(*kernel, b);

  gp::TrainingOptions options;
  options.optimizer = args.optimizer;
  options.restarts = args.restarts;
  options.seed = args.seed;
  options.threads = args.threads;
  options.jitter.initial_jitter = args.jitter;
  options.regressor = args.regressor;
  require(args.inducing >= 1, "--inducing must be >= 1, got ", args.inducing);
  options.sparse.inducing = args.inducing;
  // One BLAS thread always: the starts run in parallel instead, and a multi-threaded BLAS sums in
  // a thread-count-dependent order, which would make θ depend on --threads.
  gp::set_blas_threads(1);
  const auto result = gp::train_hyperparameters(*kernel, X, Y, options);

  nlohmann::ordered_json out;
  out["lml"] = result.kernel ? nlohmann::json(result.log_marginal_likelihood) : nlohmann::json();
  nlohmann::ordered_json theta = nlohmann::ordered_json::object();
  if (result.kernel) {
    for (const auto& p : result.kernel->hyperparameters()) theta[p.name] = p.value;
  }
  out["theta"] = theta;
  out["kernel"] = result.kernel ? result.kernel->to_string() : "";
  out["seconds"] = result.seconds;
  out["evaluations"] = result.evaluations;
  out["status"] = hyperopt::to_string(result.status);
  out["message"] = result.message;
  out["failed_evaluations"] = result.failed_evaluations;
  out["cached_evaluations"] = result.cached_evaluations;
  out["n"] = X.rows();
  out["regressor"] = args.regressor;
  if (result.inducing_inputs.size() > 0) out["inducing"] = result.inducing_inputs.rows();
  out["optimizer"] = args.optimizer;
  out["restarts"] = args.restarts;
  out["seed"] = args.seed;
  out["threads"] = args.threads;
  if (result.kernel) {
    // How well the trained GP's posterior mean reproduces the training targets.
    gp::RegressorOptions regressor_options;
    regressor_options.sparse.jitter = options.jitter;
    regressor_options.sparse.inducing_inputs = result.inducing_inputs;
    const auto fitted = gp::make_regressor(args.regressor, regressor_options);
    fitted->fit(*result.kernel, X, Y);
    gp::BatchPrediction prediction;
    fitted->predict(X, prediction, false);
    out["train_rmse"] =
        std::sqrt((prediction.mean - Y).squaredNorm() / static_cast<double>(Y.size()));
  }
  out["peak_memory_bytes"] = peak_memory_bytes();
  std::cout << out.dump() << std::endl;
  return result.usable() ? 0 : 1;
}

void add_gp_train(CLI::App& app) {
  auto args = std::make_shared<GpTrainArguments>();
  auto* cmd = app.add_subcommand("gp-train", "Train GP hyper-parameters on a CSV; prints JSON");
  cmd->add_option("--data", args->data, "CSV file with a header row")->required();
  cmd->add_option("--inputs", args->inputs, "input columns, comma-separated")->required();
  cmd->add_option("--outputs", args->outputs, "output columns, comma-separated")->required();
  cmd->add_option("--kernel", args->kernel,
                  "kernel spec or preset, e.g. const*rbf(ard)+white\n" + kernels::kernel_help())
      ->capture_default_str();
  cmd->add_option("--bounds", args->bounds, "GROUP=LOWER:UPPER, e.g. rbf.length_scale=0.01:1");
  cmd->add_option("--optimizer", args->optimizer,
                  "one of " + join_names(hyperopt::optimizer_names()))
      ->capture_default_str();
  cmd->add_option("--restarts", args->restarts, "random restarts besides the initial point")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the restart points")->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads running the restarts")
      ->capture_default_str();
  cmd->add_option("--every", args->every, "use every k-th row of the file")->capture_default_str();
  cmd->add_option("--jitter", args->jitter, "diagonal jitter of the factorisation")
      ->capture_default_str();
  cmd->add_option("--regressor", args->regressor,
                  "the training objective, one of " + join_names(gp::regressor_names()))
      ->capture_default_str();
  cmd->add_option("--inducing", args->inducing, "inducing inputs M of a sparse regressor")
      ->capture_default_str();
  cmd->callback([args] {
    const int code = run_gp_train(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_gp_train);

}  // namespace ilosa::app
