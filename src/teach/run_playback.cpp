#include "teach/run_playback.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "control/simbody_panda.hpp"
#include "learners/model_file.hpp"
#include "session/recording.hpp"
#include "teach/field_slice.hpp"

namespace ilosa::teach {
namespace {

// The columns the page plays, in the order of values_ (experiments/timeseries.hpp names them).
const std::vector<std::string>& played_columns() {
  static const std::vector<std::string> columns = {
      "phase",    "episode", "t",  "q1", "q2",   "q3", "q4", "q5", "q6", "q7", "x",
      "y",        "z",       "vx", "vy", "vz",   "ax", "ay", "az", "kx", "ky", "kz",
      "variance", "ux",      "uy", "uz", "goal", "fx", "fy", "fz", "dx", "dy", "dz"};
  return columns;
}
enum Column : int {
  kPhase = 0,
  kEpisode = 1,
  kT = 2,
  kQ = 3,
  kX = 10,
  kV = 13,
  kA = 16,
  kK = 19,
  kVariance = 22,
  kU = 23,
  kGoal = 26,
  kF = 27,
  kD = 30
};

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  require(in.good(), path, ": cannot read the file (is this the folder of one run?)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(detail::concat(path, ": not JSON: ", e.what()));
  }
}

nlohmann::json vec(const Eigen::MatrixXd& m, Eigen::Index row, int first, int n) {
  nlohmann::json out = nlohmann::json::array();
  for (int j = 0; j < n; ++j) out.push_back(m(row, first + j));
  return out;
}

}  // namespace

struct RunPlayback::Impl {
  std::unique_ptr<learners::IlosaLearner> learner;
  mutable std::mutex mutex;  // the link kinematics and the field's learner copy are not shared
  mutable LinkPoses links;
  mutable FieldSlice field;
  double prior_variance = 0.0;
};

RunPlayback::RunPlayback(const std::string& run_dir) : impl_(std::make_unique<Impl>()) {
  require(std::filesystem::is_directory(run_dir), "--run: '", run_dir, "' is not a folder");
  const std::string metrics_path = run_dir + "/metrics.json";
  const std::string series_path = run_dir + "/timeseries.csv";
  const std::string model_path = run_dir + "/model.json";

  const nlohmann::json metrics = read_json_file(metrics_path);
  require(metrics.is_object() && metrics.contains("config") && metrics["config"].is_object(),
          metrics_path, ": no 'config' object (written by `ilosa run`?)");
  const nlohmann::json& config = metrics["config"];
  require(config.contains("task") && config["task"].is_object() &&
              config["task"].contains("name") && config["task"]["name"].is_string(),
          metrics_path, ": config.task.name is missing or not a string");
  session::SessionSetup setup;
  setup.task = config["task"]["name"].get<std::string>();
  if (config["task"].contains("parameters")) {
    const nlohmann::json& parameters = config["task"]["parameters"];
    require(parameters.is_object(), metrics_path, ": config.task.parameters must be an object");
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
      require(it->is_number(), metrics_path, ": config.task.parameters.", it.key(),
              " must be a number, got ", JsonText(*it));
      setup.task_parameters[it.key()] = it->get<double>();
    }
  }
  std::unique_ptr<session::TeachingSession> session;
  try {
    session = session::make_simulated_session(setup, /*write_saves=*/false);
  } catch (const InvalidInput& e) {
    throw InvalidInput(detail::concat(metrics_path, ": config.task: ", e.what()));
  }
  const session::SessionWorld* world = session->world();
  ILOSA_DEMAND(world != nullptr);  // a simulated session always has one
  scene_ = scene_json(world->simulation().scene_contents(), world->task());

  const CsvTable table = CsvTable::read(series_path);
  try {
    values_ = table.columns(played_columns());
  } catch (const InvalidInput& e) {
    throw InvalidInput(detail::concat(series_path, ": ", e.what()));
  }
  require(values_.rows() > 0, series_path, ": no rows");
  for (Eigen::Index r = 0; r < values_.rows(); ++r) {
    for (Eigen::Index c = 0; c < values_.cols(); ++c) {
      require(std::isfinite(values_(r, c)), series_path, ": row ", r + 2, ", column '",
              played_columns()[static_cast<std::size_t>(c)], "': not a finite number");
    }
    require(values_(r, kPhase) == 1.0 || values_(r, kPhase) == 2.0, series_path, ": row ", r + 2,
            ", column 'phase': must be 1 (interaction) or 2 (evaluation), got ",
            values_(r, kPhase));
  }

  try {
    impl_->learner = learners::model_from_json(read_json_file(model_path));
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    throw InvalidInput(what.rfind(model_path, 0) == 0 ? what
                                                      : detail::concat(model_path, ": ", what));
  }
  learners::IlosaLearner& learner = *impl_->learner;
  impl_->field.set_model(learner.config(), learner.state(), 0);
  // The prior variance is the kernel's, the same everywhere: read it off one command.
  learners::Command command = learner.make_command();
  learner.command(values_.block<1, 3>(0, kX).transpose(), Eigen::Vector4d(0, 1, 0, 0), command);
  impl_->prior_variance = command.prior_variance;

  nlohmann::json episodes = nlohmann::json::array();
  for (Eigen::Index r = 0; r < values_.rows(); ++r) {
    if (r == 0 || values_(r, kPhase) != values_(r - 1, kPhase) ||
        values_(r, kEpisode) != values_(r - 1, kEpisode)) {
      episodes.push_back({{"phase", values_(r, kPhase) == 1.0 ? "interaction" : "evaluation"},
                          {"episode", static_cast<int>(values_(r, kEpisode))},
                          {"first", r}});
    }
    episodes.back()["last"] = r;
  }
  // The policy period: the time between two rows of one episode (the page plays at it).
  double period_s = 0.01;
  for (Eigen::Index r = 1; r < values_.rows(); ++r) {
    if (values_(r, kEpisode) == values_(r - 1, kEpisode) && values_(r, kT) > values_(r - 1, kT)) {
      period_s = values_(r, kT) - values_(r - 1, kT);
      break;
    }
  }
  summary_ = {{"view", true},
              {"period_s", period_s},
              {"run", metrics.value("id", std::filesystem::path(run_dir).filename().string())},
              {"task", setup.task},
              {"rows", values_.rows()},
              {"episodes", episodes},
              {"metrics", metrics.value("metrics", nlohmann::json::object())},
              {"n_data", static_cast<long>(learner.size())}};
}

RunPlayback::~RunPlayback() = default;

nlohmann::json RunPlayback::frame(Eigen::Index row) const {
  require(row >= 0 && row < values_.rows(), "frame: row must be in [0, ", values_.rows() - 1,
          "], got ", row);
  const Eigen::MatrixXd& m = values_;
  control::Vector7d q = m.block<1, 7>(row, kQ).transpose();
  nlohmann::json out;
  out["row"] = row;
  out["phase"] = m(row, kPhase) == 1.0 ? "interaction" : "evaluation";
  out["episode"] = static_cast<int>(m(row, kEpisode));
  out["t"] = m(row, kT);
  out["q"] = vec(m, row, kQ, 7);
  out["tcp"] = vec(m, row, kX, 3);
  out["tcp_velocity"] = vec(m, row, kV, 3);
  out["attractor"] = vec(m, row, kA, 3);
  out["attractor_distance"] = {m(row, kA) - m(row, kX), m(row, kA + 1) - m(row, kX + 1),
                               m(row, kA + 2) - m(row, kX + 2)};
  out["stiffness"] = vec(m, row, kK, 3);
  out["variance"] = m(row, kVariance);
  out["prior_variance"] = impl_->prior_variance;
  out["has_learner"] = true;
  out["teleop"] = vec(m, row, kU, 3);
  out["goal"] = m(row, kGoal) != 0.0;
  out["contact_force"] = vec(m, row, kF, 3);
  out["disturbance"] = vec(m, row, kD, 3);
  out["gripper"] = 0.0;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  out["links"] = impl_->links.at(q);
  return out;
}

nlohmann::json RunPlayback::field(Eigen::Index row) const {
  require(row >= 0 && row < values_.rows(), "field: row must be in [0, ", values_.rows() - 1,
          "], got ", row);
  const Eigen::Vector3d tcp = values_.block<1, 3>(row, kX).transpose();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->field.at(tcp);
}

}  // namespace ilosa::teach
