#pragma once
// LearnerConfig as JSON (inside model files) and as a YAML/JSON config file (`--config`).
// Keys are the field names of LearnerConfig; an unknown key or a value of the wrong type is an
// InvalidInput error naming the key, and the result is validated.
#include <string>

#include <nlohmann/json.hpp>

#include "learners/learner_config.hpp"

namespace ilosa::learners {

/// Every field, by name.
nlohmann::json config_to_json(const LearnerConfig& config);

/// Overrides the fields of `base` named in `object` (a JSON object), then validates.
LearnerConfig config_from_json(const nlohmann::json& object, LearnerConfig base = {});

/// Reads a YAML (or JSON) mapping of field names to values from `path` over `base`.
LearnerConfig read_config_file(const std::string& path, LearnerConfig base = {});

}  // namespace ilosa::learners
