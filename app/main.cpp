// mamp: the multi-arm manipulation planner's command-line program. Thin by design: it parses
// arguments, calls the library and prints; every command lives in app/cli/.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "mamp/core/input_error.h"
#include "mamp/planners/time_scale.h"

int main(int argc, char** argv) {
  using namespace mamp::cli;
  CLI::App app{
      "mamp: multi-arm manipulation planning (after Koga, Lastennet, Latombe and Li, 1992)"};
  app.require_subcommand(1);
  auto commands = makeCommands();
  std::vector<std::pair<CLI::App*, Command*>> registered;
  for (auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command->name(), command->summary());
    command->configure(*sub);
    registered.emplace_back(sub, command.get());
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    mamp::planners::plannerTimeScale();  // a bad MAMP_TIME_SCALE is refused before any work
    for (auto& [sub, command] : registered)
      if (sub->parsed()) return command->run();
  } catch (const mamp::InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mamp: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return kBadInput;
}
