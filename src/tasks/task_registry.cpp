#include "tasks/task_registry.hpp"

#include "common/errors.hpp"
#include "tasks/insert_plug_task.hpp"
#include "tasks/push_box_task.hpp"
#include "tasks/unplug_task.hpp"
#include "tasks/wipe_board_task.hpp"

namespace ilosa::tasks {

TaskRegistry& task_registry() {
  static TaskRegistry registry("task", [](TaskRegistry& r) {
    r.add("insert-plug", "insert a plug into a socket with a tight clearance (experiment D)",
          make_insert_plug_task);
    r.add("push-box", "push a box to a goal; contact is lost half way (experiment B)",
          make_push_box_task);
    r.add("unplug", "pull a plug out of its socket (experiments A, A')", make_unplug_task);
    r.add("wipe-board", "wipe a board in loops, pressing on it (experiment C)",
          make_wipe_board_task);
  });
  return registry;
}

std::unique_ptr<Task> make_task(const std::string& name, const ParameterMap& parameters) {
  return task_registry().make(name, parameters);
}

std::vector<std::string> task_names() { return task_registry().names(); }

std::vector<ParameterSpec> task_parameter_specs(const std::string& name) {
  return task_registry().make(name, {})->parameters().specs();
}

}  // namespace ilosa::tasks
