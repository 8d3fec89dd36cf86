#include "experiments/yaml_json.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.hpp"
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

/// The length of the well-formed UTF-8 sequence at text[i], or 0 if it is malformed.
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

/// Configs are UTF-8 (YAML 1.2); other bytes would otherwise surface later as a JSON library
/// error that names neither the file nor the place.
void require_utf8(const std::string& text, const std::string& source) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_sequence_length(text, i);
    require(length > 0, source, ": line ", line, " column ", column, ": byte 0x",
            "0123456789abcdef"[static_cast<unsigned char>(text[i]) >> 4],
            "0123456789abcdef"[static_cast<unsigned char>(text[i]) & 0xF],
            " is not UTF-8 (save the file as UTF-8)");
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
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
  require(text.size() <= kMaxYamlBytes, source, ": ", text.size(),
          " bytes is larger than the limit of ", kMaxYamlBytes, " bytes for a config");
  require_utf8(text, source);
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
