#include "lasa/lasa_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.hpp"
#include "common/config_text.hpp"
#include "common/errors.hpp"
#include "common/registry.hpp"
#include "gp/regressor_registry.hpp"
#include "hyperopt/registry.hpp"
#include "kernels/kernel_registry.hpp"
#include "learners/stabilizer.hpp"

namespace ilosa::lasa {
namespace {

using FieldRef = std::variant<double*, int*, long*, std::uint64_t*, bool*, std::string*>;

struct Field {
  const char* name;
  FieldRef ref;
};

// The one list of fields: adding a field to LasaConfig means adding one line here.
std::vector<Field> fields(LasaConfig& c) {
  return {
      {"unit_m", &c.unit_m},
      {"first_sample", &c.first_sample},
      {"every", &c.every},
      {"kernel", &c.kernel},
      {"regressor", &c.regressor},
      {"inducing", &c.inducing},
      {"optimizer", &c.optimizer},
      {"restarts", &c.restarts},
      {"seed", &c.seed},
      {"threads", &c.threads},
      {"jitter", &c.jitter},
      {"optimizer_function_tolerance", &c.optimizer_function_tolerance},
      {"optimizer_gradient_tolerance", &c.optimizer_gradient_tolerance},
      {"optimizer_max_evaluations", &c.optimizer_max_evaluations},
      {"stabilizer", &c.stabilizer},
      {"stabilizer_max_speed_m_per_s", &c.stabilizer_max_speed_m_per_s},
      {"uncertainty_modulation", &c.uncertainty_modulation},
      {"modulation_threshold", &c.modulation_threshold},
      {"duration_factor", &c.duration_factor},
      {"goal_tolerance_m", &c.goal_tolerance_m},
      {"convergence_grid", &c.convergence_grid},
      {"convergence_margin", &c.convergence_margin},
      {"figures", &c.figures},
  };
}

std::string known_keys() {
  LasaConfig scratch;
  std::string out;
  for (const auto& f : fields(scratch)) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

void positive(double value, const char* name) {
  require(std::isfinite(value) && value > 0, "lasa config: ", name, " must be > 0, got ", value);
}

void require_name(const std::string& value, const std::vector<std::string>& names,
                  const char* field) {
  require(std::find(names.begin(), names.end(), value) != names.end(), "lasa config: ", field,
          " must be one of ", join_names(names), ", got '", value, "'");
}

}  // namespace

void LasaConfig::validate() const {
  positive(unit_m, "unit_m");
  require(first_sample >= 0, "lasa config: first_sample must be >= 0, got ", first_sample);
  require(every >= 1, "lasa config: every must be >= 1, got ", every);
  require(!kernel.empty(), "lasa config: kernel must not be empty");
  try {
    kernels::make_kernel(kernel);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string("lasa config: kernel is not a kernel spec: ") + e.what());
  }
  require_name(regressor, gp::regressor_names(), "regressor");
  require_name(optimizer, hyperopt::optimizer_names(), "optimizer");
  require(inducing >= 1 && inducing <= kMaxInducing, "lasa config: inducing must be in [1, ",
          kMaxInducing, "], got ", inducing);
  require(restarts >= 0 && restarts <= kMaxRestarts, "lasa config: restarts must be in [0, ",
          kMaxRestarts, "], got ", restarts);
  require(threads >= 0 && threads <= kMaxThreads, "lasa config: threads must be in [0, ",
          kMaxThreads, "], got ", threads);
  require(std::isfinite(jitter) && jitter >= 0, "lasa config: jitter must be >= 0, got ", jitter);
  require(std::isfinite(optimizer_function_tolerance) && optimizer_function_tolerance >= 0,
          "lasa config: optimizer_function_tolerance must be >= 0, got ",
          optimizer_function_tolerance);
  require(std::isfinite(optimizer_gradient_tolerance) && optimizer_gradient_tolerance >= 0,
          "lasa config: optimizer_gradient_tolerance must be >= 0, got ",
          optimizer_gradient_tolerance);
  require(optimizer_max_evaluations >= 1 && optimizer_max_evaluations <= kMaxEvaluations,
          "lasa config: optimizer_max_evaluations must be in [1, ", kMaxEvaluations, "], got ",
          optimizer_max_evaluations);
  require_name(stabilizer, learners::stabilizer_names(), "stabilizer");
  positive(stabilizer_max_speed_m_per_s, "stabilizer_max_speed_m_per_s");
  require(modulation_threshold >= 0 && modulation_threshold < 1,
          "lasa config: modulation_threshold must be in [0, 1), got ", modulation_threshold);
  positive(duration_factor, "duration_factor");
  positive(goal_tolerance_m, "goal_tolerance_m");
  require(convergence_grid >= 0 && convergence_grid != 1 && convergence_grid <= kMaxConvergenceGrid,
          "lasa config: convergence_grid must be 0 (off) or in [2, ", kMaxConvergenceGrid,
          "], got ", convergence_grid);
  require(std::isfinite(convergence_margin) && convergence_margin >= 0,
          "lasa config: convergence_margin must be >= 0, got ", convergence_margin);
}

nlohmann::ordered_json config_to_json(const LasaConfig& config) {
  LasaConfig copy = config;
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& f : fields(copy))
    std::visit([&](auto* target) { out[f.name] = *target; }, f.ref);
  return out;
}

LasaConfig read_lasa_config(const std::string& path, LasaConfig base) {
  return parse_lasa_config(read_file(path), path, std::move(base));
}

LasaConfig parse_lasa_config(const std::string& text, const std::string& path, LasaConfig base) {
  require_config_text(text, "lasa config " + path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput("lasa config " + path + ": not valid YAML: " + e.what());
  }
  if (!root.IsNull()) {
    require(root.IsMap(), "lasa config ", path, ": expected a mapping of field names to values");
    auto all = fields(base);
    std::set<std::string> seen;
    for (const auto& item : root) {
      require(item.first.IsScalar(), "lasa config ", path, ": line ", item.first.Mark().line + 1,
              ": a key must be a field name, not a list or mapping");
      const std::string key = item.first.Scalar();
      require(seen.insert(key).second, "lasa config ", path, ": key '", key, "' given twice");
      const Field* field = nullptr;
      for (const auto& f : all)
        if (key == f.name) field = &f;
      require(field != nullptr, "lasa config ", path, ": unknown key '", key,
              "'; known keys: ", known_keys());
      require(item.second.IsScalar(), "lasa config ", path, ": ", key, " must be a scalar");
      // YAML scalars carry no type: read them as the field's type.
      std::visit(
          [&](auto* target) {
            using T = std::remove_pointer_t<decltype(target)>;
            try {
              *target = item.second.as<T>();
            } catch (const YAML::Exception&) {
              throw InvalidInput("lasa config " + path + ": " + key +
                                 " has a value of the wrong type: '" + item.second.Scalar() + "'");
            }
          },
          field->ref);
    }
  }
  base.validate();
  return base;
}

}  // namespace ilosa::lasa
