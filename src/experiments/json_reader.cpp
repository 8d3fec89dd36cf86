#include "experiments/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "common/json_text.hpp"

namespace ilosa::experiments {

std::string join_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

void fail_field(const std::string& path, const std::string& what, const nlohmann::json& value) {
  throw InvalidInput(path + ": " + what + ", got " + JsonText(value).str());
}

JsonReader::JsonReader(const nlohmann::json& object, std::string path)
    : object_(&object), path_(std::move(path)) {
  if (object.is_null()) {
    object_ = &empty_;
    return;
  }
  if (!object.is_object())
    fail_field(path_.empty() ? "<document>" : path_, "must be a mapping", object);
}

bool JsonReader::has(const std::string& key) const {
  return object_->contains(key) && !(*object_)[key].is_null();
}

const nlohmann::json& JsonReader::raw(const std::string& key) {
  known_.insert(key);
  static const nlohmann::json null_value;
  const auto it = object_->find(key);
  return it == object_->end() ? null_value : *it;
}

double JsonReader::number(const std::string& key, double fallback) {
  const auto& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_number()) fail_field(field_path(key), "must be a number", v);
  return v.get<double>();
}

double JsonReader::number_in(const std::string& key, double fallback, double low, double high) {
  const double x = number(key, fallback);
  if (std::isnan(x) || x < low || x > high) {
    std::string what =
        "must be in [" + nlohmann::json(low).dump() + ", " + nlohmann::json(high).dump() + "]";
    if (std::isinf(high)) what = "must be >= " + nlohmann::json(low).dump();
    fail_field(field_path(key), what, x);
  }
  return x;
}

double JsonReader::positive(const std::string& key, double fallback) {
  const double x = number(key, fallback);
  if (!(std::isfinite(x) && x > 0)) fail_field(field_path(key), "must be a finite number > 0", x);
  return x;
}

long long JsonReader::integer_at_least(const std::string& key, long long fallback, long long low,
                                       long long high) {
  const auto& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_number_integer())
    fail_field(field_path(key), "must be an integer >= " + std::to_string(low), v);
  // Compared as unsigned first: a value above LLONG_MAX would turn negative as a long long.
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(high)
                             : v.get<long long>() > high)
    fail_field(field_path(key), "must be an integer <= " + std::to_string(high), v);
  if (v.get<long long>() < low)
    fail_field(field_path(key), "must be an integer >= " + std::to_string(low), v);
  return v.get<long long>();
}

std::uint64_t JsonReader::seed(const std::string& key, std::uint64_t fallback) {
  const auto& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_number_integer() ||
      (v.is_number_integer() && !v.is_number_unsigned() && v.get<long long>() < 0))
    fail_field(field_path(key), "must be a non-negative integer", v);
  return v.get<std::uint64_t>();
}

bool JsonReader::boolean(const std::string& key, bool fallback) {
  const auto& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_boolean()) fail_field(field_path(key), "must be true or false", v);
  return v.get<bool>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
  const auto& v = raw(key);
  if (v.is_null()) return fallback;
  if (!v.is_string() || v.get<std::string>().empty())
    fail_field(field_path(key), "must be a non-empty string", v);
  return v.get<std::string>();
}

std::vector<std::string> JsonReader::strings(const std::string& key,
                                             const std::vector<std::string>& fallback) {
  const auto& v = raw(key);
  if (v.is_null()) return fallback;
  if (v.is_string() && !v.get<std::string>().empty()) return {v.get<std::string>()};
  const bool ok = v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const auto& e) {
                    return e.is_string() && !e.template get<std::string>().empty();
                  });
  if (!ok) fail_field(field_path(key), "must be a non-empty string or a list of them", v);
  return v.get<std::vector<std::string>>();
}

void JsonReader::finish() const {
  for (auto it = object_->begin(); it != object_->end(); ++it) {
    if (known_.count(it.key())) continue;
    std::string known;
    for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
    throw InvalidInput(field_path(it.key()) + ": unknown key; known keys here: " + known);
  }
}

}  // namespace ilosa::experiments
