#pragma once
// YAML documents as JSON values, so that configs are handled in one form (merge patches for
// variants, dotted paths for sweeps, the resolved config inside every result). YAML scalars carry
// no type: a plain scalar becomes a bool (true/false), an integer, a number, or null (~, null, an
// empty value) when it reads as one, and a string otherwise; a quoted scalar is always a string.
#include <string>

#include <nlohmann/json.hpp>

namespace ilosa::experiments {

/// Parses YAML (JSON is YAML too). Errors name `source`, the line and the column.
nlohmann::json parse_yaml(const std::string& text, const std::string& source);

/// Reads and parses the file at `path`.
nlohmann::json read_yaml_file(const std::string& path);

}  // namespace ilosa::experiments
