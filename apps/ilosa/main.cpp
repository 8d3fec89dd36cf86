// ilosa: the command-line front of ILoSA-C++. `ilosa --help` lists the subcommands.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ILoSA-C++: interactive learning of stiffness and attractors"};
  app.require_subcommand(1);
  for (auto adder : ilosa::app::command_registry()) adder(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand's own exit code
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const ilosa::InvalidInput& e) {
    std::cerr << "ilosa: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ilosa: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
