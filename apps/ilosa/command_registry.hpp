#pragma once
// Subcommands of the `ilosa` program register themselves here, one file each:
//
//   void add_sim(CLI::App& app);          // declares the options and the callback
//   ILOSA_REGISTER_COMMAND(add_sim);
//
// Callbacks report bad input by throwing ilosa::InvalidInput; main turns that into exit code 2.
#include <functional>
#include <vector>

namespace CLI {
class App;
}

namespace ilosa::app {

using CommandAdder = void (*)(CLI::App&);

/// All registered subcommands, in registration order.
std::vector<CommandAdder>& command_registry();

struct CommandRegistration {
  explicit CommandRegistration(CommandAdder adder) { command_registry().push_back(adder); }
};

}  // namespace ilosa::app

#define ILOSA_REGISTER_COMMAND(adder) \
  static const ::ilosa::app::CommandRegistration adder##_registration { &adder }
