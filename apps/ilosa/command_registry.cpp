#include "ilosa/command_registry.hpp"

namespace ilosa::app {

std::vector<CommandAdder>& command_registry() {
  static std::vector<CommandAdder> registry;
  return registry;
}

}  // namespace ilosa::app
