// ilosa: the command-line front of ILoSA-C++. `ilosa --help` lists the subcommands.
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"

namespace {

bool is_subcommand(const CLI::App& app, const std::string& name) {
  try {
    return app.get_subcommand(name) != nullptr;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ILoSA-C++: interactive learning of stiffness and attractors"};
  app.require_subcommand(1);
  for (auto adder : ilosa::app::command_registry()) adder(app);
  // CLI11 reports a mistyped subcommand only as "A subcommand is required"; name it and list
  // the known ones instead.
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(app, argv[1])) {
    std::string known;
    for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    std::cerr << "ilosa: error: unknown subcommand '" << argv[1]
              << "'; the subcommands are: " << known << " (ilosa --help)\n";
    return 2;
  }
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
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder that cannot be created or a path that cannot be used: the user's to fix.
    std::cerr << "ilosa: error: cannot use '" << e.path1().string() << "'"
              << (e.path2().empty() ? "" : " / '" + e.path2().string() + "'") << ": "
              << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ilosa: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
