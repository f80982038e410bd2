#include "cli/command.h"

namespace mamp::cli {

std::unique_ptr<Command> makeCheckCommand();
std::unique_ptr<Command> makeRenderCommand();
std::unique_ptr<Command> makeQueryCommand();
std::unique_ptr<Command> makePlannersCommand();
std::unique_ptr<Command> makeValidateCommand();
std::unique_ptr<Command> makePlanCommand();
std::unique_ptr<Command> makeBenchCommand();
std::unique_ptr<Command> makeImportOmplAppCommand();
std::unique_ptr<Command> makeViewCommand();
std::unique_ptr<Command> makeGenerateCommand();

std::vector<std::unique_ptr<Command>> makeCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(makeCheckCommand());
  commands.push_back(makeRenderCommand());
  commands.push_back(makePlanCommand());
  commands.push_back(makeQueryCommand());
  commands.push_back(makePlannersCommand());
  commands.push_back(makeBenchCommand());
  commands.push_back(makeValidateCommand());
  commands.push_back(makeImportOmplAppCommand());
  commands.push_back(makeViewCommand());
  commands.push_back(makeGenerateCommand());
  return commands;
}

}  // namespace mamp::cli
