#include "learners/config_io.hpp"

#include <functional>
#include <set>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.hpp"
#include "common/config_text.hpp"
#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "learners/config_field_error.hpp"

namespace ilosa::learners {
namespace {

using FieldRef = std::variant<double*, int*, unsigned*, bool*, std::string*>;

struct Field {
  const char* name;
  FieldRef ref;
};

// The one list of fields: adding a field to LearnerConfig means adding one line here.
std::vector<Field> fields(LearnerConfig& c) {
  return {
      {"min_stiffness_n_per_m", &c.min_stiffness_n_per_m},
      {"max_stiffness_n_per_m", &c.max_stiffness_n_per_m},
      {"mean_stiffness_n_per_m", &c.mean_stiffness_n_per_m},
      {"min_stiffness_increment_n_per_m", &c.min_stiffness_increment_n_per_m},
      {"max_stiffness_increment_n_per_m", &c.max_stiffness_increment_n_per_m},
      {"min_stiffness_target_n_per_m", &c.min_stiffness_target_n_per_m},
      {"max_stiffness_target_n_per_m", &c.max_stiffness_target_n_per_m},
      {"rotational_stiffness_nm_per_rad", &c.rotational_stiffness_nm_per_rad},
      {"nullspace_stiffness_nm_per_rad", &c.nullspace_stiffness_nm_per_rad},
      {"attractor_distance_limit_m", &c.attractor_distance_limit_m},
      {"resampling_step", &c.resampling_step},
      {"max_orientation_step_fraction", &c.max_orientation_step_fraction},
      {"add_point_threshold", &c.add_point_threshold},
      {"stiffness_modulation_threshold", &c.stiffness_modulation_threshold},
      {"nullspace_modulation_threshold", &c.nullspace_modulation_threshold},
      {"feedback_dead_band", &c.feedback_dead_band},
      {"stiffness_comparison_tolerance_n_per_m", &c.stiffness_comparison_tolerance_n_per_m},
      {"goal_labelling", &c.goal_labelling},
      {"update_rule", &c.update_rule},
      {"clip_pseudo_inverse", &c.clip_pseudo_inverse},
      {"stabilizer", &c.stabilizer},
      {"max_stabilizing_force_n", &c.max_stabilizing_force_n},
      {"force_split", &c.force_split},
      {"attractor_kernel", &c.attractor_kernel},
      {"nullspace_kernel", &c.nullspace_kernel},
      {"regressor", &c.regressor},
      {"inducing", &c.inducing},
      {"inducing_selection", &c.inducing_selection},
      {"gp_jitter", &c.gp_jitter},
      {"optimizer", &c.optimizer},
      {"optimizer_restarts", &c.optimizer_restarts},
      {"optimizer_seed", &c.optimizer_seed},
      {"recording_rate_hz", &c.recording_rate_hz},
      {"control_rate_hz", &c.control_rate_hz},
  };
}

std::string known_keys() {
  LearnerConfig scratch;
  std::string out;
  for (const auto& f : fields(scratch)) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

Field& find_field(std::vector<Field>& all, const std::string& key) {
  for (auto& f : all)
    if (key == f.name) return f;
  throw InvalidInput("learner config: unknown key '" + key + "'; known keys: " + known_keys());
}

void assign_from_json(const Field& field, const nlohmann::json& value) {
  const std::string name = field.name;
  auto fail = [&](const char* expected) {
    throw InvalidField(name, std::string("must be ") + expected + ", got " + JsonText(value).str());
  };
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double>) {
          if (!value.is_number()) fail("a number");
          *target = value.get<double>();
        } else if constexpr (std::is_same_v<T, int>) {
          if (!value.is_number_integer()) fail("an integer");
          *target = value.get<int>();
        } else if constexpr (std::is_same_v<T, unsigned>) {
          if (!value.is_number_unsigned()) fail("a non-negative integer");
          *target = value.get<unsigned>();
        } else if constexpr (std::is_same_v<T, bool>) {
          if (!value.is_boolean()) fail("true or false");
          *target = value.get<bool>();
        } else {
          if (!value.is_string()) fail("a string");
          *target = value.get<std::string>();
        }
      },
      field.ref);
}

// YAML scalars carry no type: read them as the field's type.
void assign_from_yaml(const Field& field, const YAML::Node& node) {
  const std::string name = field.name;
  require_field(node.IsScalar(), name, "must be a scalar");
  const std::string text = node.Scalar();
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        try {
          *target = node.as<T>();
        } catch (const YAML::Exception&) {
          throw InvalidField(name, "has a value of the wrong type: '" + text + "'");
        }
      },
      field.ref);
}

}  // namespace

nlohmann::json config_to_json(const LearnerConfig& config) {
  LearnerConfig copy = config;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& f : fields(copy))
    std::visit([&](auto* target) { out[f.name] = *target; }, f.ref);
  return out;
}

LearnerConfig config_from_json(const nlohmann::json& object, LearnerConfig base) {
  require(object.is_object(), "learner config: expected an object of field names, got ",
          JsonText(object));
  auto all = fields(base);
  for (auto it = object.begin(); it != object.end(); ++it)
    assign_from_json(find_field(all, it.key()), it.value());
  base.validate();
  return base;
}

LearnerConfig read_config_file(const std::string& path, LearnerConfig base) {
  const std::string text = read_file(path);
  require_config_text(text, "learner config " + path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput("learner config " + path + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) {
    base.validate();
    return base;
  }
  require(root.IsMap(), "learner config ", path, ": expected a mapping of field names to values");
  auto all = fields(base);
  std::set<std::string> seen;
  for (const auto& item : root) {
    require(item.first.IsScalar(), "learner config ", path, ": line ", item.first.Mark().line + 1,
            ": a key must be a field name, not a list or mapping");
    const std::string key = item.first.Scalar();
    require(seen.insert(key).second, "learner config ", path, ": key '", key, "' given twice");
    assign_from_yaml(find_field(all, key), item.second);
  }
  base.validate();
  return base;
}

}  // namespace ilosa::learners
