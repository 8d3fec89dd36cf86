#pragma once
// Tasks by name, as experiment configs and the command line name them. The built-in entries are
// added in task_registry.cpp when the registry is first used (a static library drops
// self-registering objects nobody references); each task's factory is declared in its own
// header. Adding a task: its header declares
// `std::unique_ptr<Task> make_<name>_task(const ParameterMap&)`, one line in task_registry.cpp
// (or task_registry().add() from a user's code), its sources in src/tasks/CMakeLists.txt.
#include <memory>
#include <string>
#include <vector>

#include "common/registry.hpp"
#include "tasks/task.hpp"

namespace ilosa::tasks {

using TaskRegistry = Registry<std::unique_ptr<Task>(const ParameterMap&)>;
/// The tasks by name, open to add() from a user's code.
TaskRegistry& task_registry();

/// Throws ilosa::InvalidInput for an unknown name (listing the known ones) or bad parameters.
std::unique_ptr<Task> make_task(const std::string& name, const ParameterMap& parameters = {});

/// The registered names, sorted.
std::vector<std::string> task_names();

/// The parameter specs of a task (for documentation and `--help`); throws like make_task.
std::vector<ParameterSpec> task_parameter_specs(const std::string& name);

}  // namespace ilosa::tasks
