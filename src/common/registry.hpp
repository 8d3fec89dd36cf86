#pragma once
// One pattern for every "thing by name" of the framework (kernels, regressors, optimisers,
// update rules, stabilisers, tasks, teacher profiles, presets): a name, a one-line description
// and a factory, looked up by configs, the command line, help texts, docs and tests.
//
// Each registry is a function-local static built on first use with its built-in entries, e.g.
//
//     Registry<std::unique_ptr<UpdateRule>(const UpdateRuleOptions&)>& update_rules() {
//       static Registry<...> registry("update rule", [](auto& r) {
//         r.add("aggregate", "every correction adds a point", [](const auto&) {...});
//       });
//       return registry;
//     }
//
// so a static link cannot drop an entry (there is no self-registering global), and code outside
// the library adds its own with add() before it reads configs (docs/extending.md). Lookups and
// additions are thread-safe; factories run outside the lock (a kernel preset's factory parses
// specs through the same registry).
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "common/errors.hpp"

namespace ilosa {

/// Joins names as configs' error messages list them: "a, b, c".
inline std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

template <typename Signature>
class Registry;

template <typename Product, typename... Args>
class Registry<Product(Args...)> {
 public:
  using Factory = std::function<Product(Args...)>;

  /// `kind` names an entry in messages ("update rule"); `builtins` adds the library's entries.
  Registry(std::string kind, const std::function<void(Registry&)>& builtins)
      : kind_(std::move(kind)) {
    builtins(*this);
  }
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// Adds an entry; an empty name or factory, or a name already taken, is an InvalidInput error.
  void add(const std::string& name, std::string description, Factory factory) {
    require(!name.empty(), kind_, " registry: the name must not be empty");
    require(static_cast<bool>(factory), kind_, " registry: '", name, "' needs a factory");
    std::lock_guard<std::mutex> lock(mutex_);
    require(entries_.count(name) == 0, kind_, " name '", name, "' is already registered");
    entries_.emplace(name, Entry{std::move(description), std::move(factory)});
  }

  bool contains(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.count(name) != 0;
  }

  /// The registered names, sorted.
  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& entry : entries_) out.push_back(entry.first);
    return out;
  }

  /// The one-line description of a registered name (for help texts and docs).
  std::string description(const std::string& name) const { return find(name).description; }

  /// Throws InvalidInput "<field>: unknown <kind> 'name'; known: a, b" unless `name` is
  /// registered (without "<field>: " for an empty field).
  void require_known(const std::string& name, const std::string& field = "") const {
    if (contains(name)) return;
    throw InvalidInput((field.empty() ? "" : field + ": ") + unknown_name_message(name));
  }

  /// Runs the factory of `name`.
  Product make(const std::string& name, Args... args) const {
    const Factory factory = find(name).factory;  // a copy: the factory runs outside the lock
    return factory(std::forward<Args>(args)...);
  }

  const std::string& kind() const { return kind_; }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };

  Entry find(const std::string& name) const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto found = entries_.find(name);
      if (found != entries_.end()) return found->second;
    }
    throw InvalidInput(unknown_name_message(name));
  }

  std::string unknown_name_message(const std::string& name) const {
    return "unknown " + kind_ + " '" + name + "'; known: " + join_names(names());
  }

  std::string kind_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace ilosa
