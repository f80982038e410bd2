#include "cli/command.h"

namespace mamp::cli {

std::unique_ptr<Command> makeCheckCommand();
std::unique_ptr<Command> makeRenderCommand();

std::vector<std::unique_ptr<Command>> makeCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(makeCheckCommand());
  commands.push_back(makeRenderCommand());
  return commands;
}

}  // namespace mamp::cli
