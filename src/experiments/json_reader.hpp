#pragma once
// Typed, path-aware reading of a JSON object: every error names the full field path and the value,
// e.g. `variants.prior-off.evaluation.rollouts: must be an integer >= 1, got 0`, and finish()
// rejects keys nobody read, listing the known ones.
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ilosa::experiments {

/// `prefix` + `key`, with a dot between unless prefix is empty.
std::string join_path(const std::string& prefix, const std::string& key);

/// Throws InvalidInput "<path>: <what>, got <value>".
[[noreturn]] void fail_field(const std::string& path, const std::string& what,
                             const nlohmann::json& value);

class JsonReader {
 public:
  /// `object` must be a JSON object (null counts as an empty one); `path` names it in errors.
  JsonReader(const nlohmann::json& object, std::string path);

  const std::string& path() const { return path_; }
  std::string field_path(const std::string& key) const { return join_path(path_, key); }
  bool has(const std::string& key) const;
  /// The raw value (null if absent); marks the key as known.
  const nlohmann::json& raw(const std::string& key);

  double number(const std::string& key, double fallback);
  /// A number in [low, high] (either end infinite for no bound).
  double number_in(const std::string& key, double fallback, double low, double high);
  /// A number > 0 and finite.
  double positive(const std::string& key, double fallback);
  /// An integer in [low, high]. The default `high` keeps every value within `int`, the type the
  /// configs store counts in, so that no value wraps around when it is stored.
  long long integer_at_least(const std::string& key, long long fallback, long long low,
                             long long high = std::numeric_limits<int>::max());
  std::uint64_t seed(const std::string& key, std::uint64_t fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  /// A non-empty string, or a non-empty list of them.
  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& fallback);

  /// Throws naming the first key that was never read, and the known keys.
  void finish() const;

 private:
  const nlohmann::json* object_;
  nlohmann::json empty_ = nlohmann::json::object();
  std::string path_;
  std::set<std::string> known_;
};

}  // namespace ilosa::experiments
