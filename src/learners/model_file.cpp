#include "learners/model_file.hpp"

#include <cmath>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "common/sha256.hpp"
#include "kernels/kernel_registry.hpp"
#include "learners/config_io.hpp"

namespace ilosa::learners {
namespace {

using nlohmann::json;

json matrix_to_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

json vector_to_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

const json& member(const json& object, const char* key, const std::string& where) {
  require(object.is_object(), "model: ", where, " must be an object");
  const auto it = object.find(key);
  require(it != object.end(), "model: ", where, " has no '", key, "'");
  return *it;
}

double number(const json& value, const std::string& where) {
  require(value.is_number(), "model: ", where, " must be a number, got ", JsonText(value));
  const double x = value.get<double>();
  require(std::isfinite(x), "model: ", where, " must be finite");
  return x;
}

long count(const json& value, const std::string& where) {
  require(value.is_number_integer() && value.get<long>() >= 0, "model: ", where,
          " must be a non-negative integer, got ", JsonText(value));
  return value.get<long>();
}

std::string text(const json& value, const std::string& where) {
  require(value.is_string(), "model: ", where, " must be a string, got ", JsonText(value));
  return value.get<std::string>();
}

// An array of rows of `cols` numbers (cols < 0: any width, the same for every row).
Eigen::MatrixXd matrix_from_json(const json& value, Eigen::Index cols, const std::string& where) {
  require(value.is_array(), "model: ", where, " must be an array of rows");
  const auto rows = static_cast<Eigen::Index>(value.size());
  if (rows > 0 && cols < 0) {
    require(value[0].is_array(), "model: ", where, "[0] must be an array");
    cols = static_cast<Eigen::Index>(value[0].size());
  }
  Eigen::MatrixXd m(rows, std::max<Eigen::Index>(cols, 0));
  for (Eigen::Index i = 0; i < rows; ++i) {
    const json& row = value[static_cast<std::size_t>(i)];
    const std::string at = where + "[" + std::to_string(i) + "]";
    require(row.is_array() && static_cast<Eigen::Index>(row.size()) == cols, "model: ", at,
            " must be an array of ", cols, " numbers");
    for (Eigen::Index j = 0; j < cols; ++j)
      m(i, j) = number(row[static_cast<std::size_t>(j)], at + "[" + std::to_string(j) + "]");
  }
  return m;
}

Eigen::VectorXd vector_from_json(const json& value, const std::string& where) {
  require(value.is_array(), "model: ", where, " must be an array of numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(value.size()));
  for (std::size_t i = 0; i < value.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = number(value[i], where + "[" + std::to_string(i) + "]");
  return v;
}

// The spec carries the values; θ is stored beside it as a check against corruption.
std::string checked_kernel(const json& spec, const json& theta, const std::string& where) {
  const std::string s = text(spec, where + ".kernel");
  auto kernel = kernels::make_kernel(s);
  kernel->bind_input_dimension(3);
  const Eigen::VectorXd stored = vector_from_json(theta, where + ".theta");
  const Eigen::VectorXd expected = kernel->log_hyperparameters();
  require(stored.size() == expected.size() && (stored - expected).cwiseAbs().maxCoeff() <= 1e-12,
          "model: ", where, ".theta does not match the kernel spec '", s, "'");
  return s;
}

}  // namespace

json model_to_json(const IlosaLearner& learner) {
  const LearnerState s = learner.state();
  json doc;
  doc["format"] = kModelFormat;
  doc["version"] = kModelVersion;
  doc["config"] = config_to_json(learner.config());
  doc["attractor_kernel"] = s.attractor_kernel_spec;
  doc["theta"] = vector_to_json(learner.attractor_kernel().log_hyperparameters());
  doc["database"] = {{"positions", matrix_to_json(s.positions_m)},
                     {"attractor_targets", matrix_to_json(s.attractor_targets_m)},
                     {"stiffness_targets", matrix_to_json(s.stiffness_targets)},
                     {"orientations", matrix_to_json(s.orientations)},
                     {"gripper", vector_to_json(s.gripper_width_m)}};
  doc["stabilizer_gain"] = s.stabilizer_gain;
  if (s.nullspace_kernel_spec.empty()) {
    doc["nullspace"] = nullptr;
  } else {
    auto kernel = kernels::make_kernel(s.nullspace_kernel_spec);
    kernel->bind_input_dimension(3);
    doc["nullspace"] = {{"kernel", s.nullspace_kernel_spec},
                        {"theta", vector_to_json(kernel->log_hyperparameters())},
                        {"positions", matrix_to_json(s.nullspace_positions_m)},
                        {"joints", matrix_to_json(s.nullspace_joints_rad)}};
    if (s.nullspace_inducing_inputs_m.size() > 0)
      doc["nullspace"]["inducing_inputs"] = matrix_to_json(s.nullspace_inducing_inputs_m);
  }
  if (s.inducing_inputs_m.size() > 0) doc["inducing_inputs"] = matrix_to_json(s.inducing_inputs_m);
  doc["counters"] = {{"feedback_steps", s.counters.feedback_steps},
                     {"modifications", s.counters.modifications},
                     {"additions", s.counters.additions},
                     {"goal_labels", s.counters.goal_labels},
                     {"goal_modifications", s.counters.goal_modifications}};
  return doc;
}

std::unique_ptr<IlosaLearner> model_from_json(const json& doc) {
  require(doc.is_object(), "model: the document must be a JSON object");
  require(text(member(doc, "format", "document"), "format") == kModelFormat,
          "model: format is not '", kModelFormat, "'");
  const json& version = member(doc, "version", "document");
  require(version.is_number_integer(), "model: version must be an integer");
  require(version.get<long>() >= 1 && version.get<long>() <= kModelVersion, "model: version ",
          version.get<long>(), " is not supported (this build reads versions 1 to ", kModelVersion,
          ")");
  const LearnerConfig config = config_from_json(member(doc, "config", "document"));
  LearnerState s;
  s.attractor_kernel_spec = checked_kernel(member(doc, "attractor_kernel", "document"),
                                           member(doc, "theta", "document"), "attractor");
  const json& db = member(doc, "database", "document");
  s.positions_m = matrix_from_json(member(db, "positions", "database"), 3, "database.positions");
  s.attractor_targets_m = matrix_from_json(member(db, "attractor_targets", "database"), 3,
                                           "database.attractor_targets");
  s.stiffness_targets = matrix_from_json(member(db, "stiffness_targets", "database"), 3,
                                         "database.stiffness_targets");
  s.orientations =
      matrix_from_json(member(db, "orientations", "database"), 4, "database.orientations");
  s.gripper_width_m = vector_from_json(member(db, "gripper", "database"), "database.gripper");
  s.stabilizer_gain = number(member(doc, "stabilizer_gain", "document"), "stabilizer_gain");
  const json& nullspace = member(doc, "nullspace", "document");
  if (!nullspace.is_null()) {
    s.nullspace_kernel_spec = checked_kernel(member(nullspace, "kernel", "nullspace"),
                                             member(nullspace, "theta", "nullspace"), "nullspace");
    s.nullspace_positions_m =
        matrix_from_json(member(nullspace, "positions", "nullspace"), 3, "nullspace.positions");
    s.nullspace_joints_rad =
        matrix_from_json(member(nullspace, "joints", "nullspace"), -1, "nullspace.joints");
    if (nullspace.contains("inducing_inputs"))
      s.nullspace_inducing_inputs_m =
          matrix_from_json(nullspace["inducing_inputs"], 3, "nullspace.inducing_inputs");
  }
  if (doc.contains("inducing_inputs"))
    s.inducing_inputs_m = matrix_from_json(doc["inducing_inputs"], 3, "inducing_inputs");
  const json& c = member(doc, "counters", "document");
  s.counters.feedback_steps = count(member(c, "feedback_steps", "counters"), "feedback_steps");
  s.counters.modifications = count(member(c, "modifications", "counters"), "modifications");
  s.counters.additions = count(member(c, "additions", "counters"), "additions");
  s.counters.goal_labels = count(member(c, "goal_labels", "counters"), "goal_labels");
  // Files written before goal labels were told apart have no such count.
  if (c.contains("goal_modifications"))
    s.counters.goal_modifications = count(c.at("goal_modifications"), "goal_modifications");
  return std::make_unique<IlosaLearner>(config, s);
}

std::string policy_sha256(const IlosaLearner& learner) {
  nlohmann::json doc = model_to_json(learner);
  doc["config"].erase("stabilizer");
  doc.erase("stabilizer_gain");
  return sha256_hex(doc.dump());
}

void save_model(const IlosaLearner& learner, const std::string& path) {
  write_file_atomically(path, model_to_json(learner).dump(1) + "\n");
}

std::unique_ptr<IlosaLearner> load_model(const std::string& path) {
  const std::string contents = read_file(path);
  json doc;
  try {
    doc = json::parse(contents);
  } catch (const json::exception& e) {
    throw InvalidInput("model " + path + ": not valid JSON (truncated or corrupted?): " + e.what());
  }
  try {
    return model_from_json(doc);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path + ": " + e.what());
  } catch (const NumericalError& e) {
    throw InvalidInput(path + ": the saved database cannot be fitted: " + e.what());
  }
}

}  // namespace ilosa::learners
