#include "experiments/yaml_json.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.hpp"
#include "common/config_text.hpp"
#include "common/errors.hpp"

namespace ilosa::experiments {
namespace {

// A plain scalar as the most specific JSON type it spells (YAML 1.2 core schema).
nlohmann::json plain_scalar(const std::string& text) {
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL")
    return nullptr;
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long integer = std::strtoll(begin, &end, 10);
  if (errno == 0 && end != begin && *end == '\0') {
    // Non-negative integers as unsigned, so that seeds read as JSON unsigned numbers.
    if (integer >= 0) return static_cast<std::uint64_t>(integer);
    return integer;
  }
  if (errno == ERANGE && end != begin && *end == '\0' && text[0] != '-') {
    // Above LLONG_MAX: still an integer while it fits 64 unsigned bits (a seed may), so that
    // a range check reports it as the integer it is.
    errno = 0;
    const unsigned long long large = std::strtoull(begin, &end, 10);
    if (errno == 0 && *end == '\0') return static_cast<std::uint64_t>(large);
  }
  errno = 0;
  const double number = std::strtod(begin, &end);
  if (errno == 0 && end != begin && *end == '\0' && std::isfinite(number)) return number;
  if (text == ".inf" || text == ".Inf" || text == "+.inf") return HUGE_VAL;
  if (text == "-.inf" || text == "-.Inf") return -HUGE_VAL;
  return text;
}

/// `values` counts the values converted so far: an alias (*name) is converted again at every
/// use, so that a few lines of aliases of aliases would otherwise expand to billions.
nlohmann::json convert(const YAML::Node& node, const std::string& source, std::size_t& values,
                       int depth = 0) {
  require(depth < kMaxYamlNesting, source, ": mappings and lists nested deeper than the limit of ",
          kMaxYamlNesting, " (line ", node.Mark().line + 1, ")");
  require(++values <= kMaxYamlValues, source, ": more than the limit of ", kMaxYamlValues,
          " values (line ", node.Mark().line + 1, "; aliases count at every use)");
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      // yaml-cpp marks quoted scalars with the tag "!".
      if (node.Tag() == "!") return node.Scalar();
      return plain_scalar(node.Scalar());
    case YAML::NodeType::Sequence: {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& item : node) out.push_back(convert(item, source, values, depth + 1));
      return out;
    }
    case YAML::NodeType::Map: {
      nlohmann::json out = nlohmann::json::object();
      for (const auto& item : node) {
        require(item.first.IsScalar(), source, ": line ", item.first.Mark().line + 1,
                ": a key must be a name, not a list or mapping");
        const std::string key = item.first.Scalar();
        require(!out.contains(key), source, ": key '", key, "' given twice (line ",
                item.first.Mark().line + 1, ")");
        out[key] = convert(item.second, source, values, depth + 1);
      }
      return out;
    }
  }
  return nullptr;
}

}  // namespace

nlohmann::json parse_yaml(const std::string& text, const std::string& source) {
  require_config_text(text, source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(source + ": not valid YAML: " + e.what());
  }
  std::size_t values = 0;
  return convert(root, source, values);
}

nlohmann::json read_yaml_file(const std::string& path) { return parse_yaml(read_file(path), path); }

}  // namespace ilosa::experiments
