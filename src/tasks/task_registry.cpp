#include "tasks/task_registry.hpp"

#include <functional>
#include <map>

#include "common/errors.hpp"
#include "tasks/insert_plug_task.hpp"
#include "tasks/push_box_task.hpp"
#include "tasks/unplug_task.hpp"
#include "tasks/wipe_board_task.hpp"

namespace ilosa::tasks {
namespace {

using Factory = std::function<std::unique_ptr<Task>(const ParameterMap&)>;

const std::map<std::string, Factory>& table() {
  static const std::map<std::string, Factory> tasks = {
      {"push-box", make_push_box_task},
      {"unplug", make_unplug_task},
      {"wipe-board", make_wipe_board_task},
      {"insert-plug", make_insert_plug_task},
  };
  return tasks;
}

const Factory& factory(const std::string& name) {
  const auto found = table().find(name);
  if (found == table().end()) {
    std::string known;
    for (const std::string& n : task_names()) known += (known.empty() ? "" : ", ") + n;
    throw InvalidInput("task: unknown name '" + name + "'; known: " + known);
  }
  return found->second;
}

}  // namespace

std::unique_ptr<Task> make_task(const std::string& name, const ParameterMap& parameters) {
  return factory(name)(parameters);
}

std::vector<std::string> task_names() {
  std::vector<std::string> names;
  for (const auto& entry : table()) names.push_back(entry.first);
  return names;
}

std::vector<ParameterSpec> task_parameter_specs(const std::string& name) {
  return factory(name)({})->parameters().specs();
}

}  // namespace ilosa::tasks
