#pragma once
// YAML documents as JSON values, so that configs are handled in one form (merge patches for
// variants, dotted paths for sweeps, the resolved config inside every result). YAML scalars carry
// no type: a plain scalar becomes a bool (true/false), an integer, a number, or null (~, null, an
// empty value) when it reads as one, and a string otherwise; a quoted scalar is always a string.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "common/config_text.hpp"

namespace ilosa::experiments {

/// Limits on a config document, far above any config of this project (the largest is a few kB
/// and nests 5 levels): a larger or deeper one is refused before it is converted.
inline constexpr std::size_t kMaxYamlBytes = kMaxConfigTextBytes;
inline constexpr int kMaxYamlNesting = 32;
/// Values (scalars, lists, mappings) in the converted document, with every alias counted at each
/// place it is used.
inline constexpr std::size_t kMaxYamlValues = 100000;

/// Parses YAML (JSON is YAML too). Errors name `source`, the line and the column; text that
/// require_config_text refuses (larger than kMaxYamlBytes, not UTF-8, control characters), nested
/// deeper than kMaxYamlNesting or holding more than kMaxYamlValues values is refused.
nlohmann::json parse_yaml(const std::string& text, const std::string& source);

/// Reads and parses the file at `path`.
nlohmann::json read_yaml_file(const std::string& path);

}  // namespace ilosa::experiments
