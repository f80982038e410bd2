// One sub-command of the mamp program: it declares its options on a CLI11 sub-app, then runs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace mamp::cli {

class Command {
 public:
  virtual ~Command() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;
  virtual void configure(CLI::App& app) = 0;
  /// Returns the process exit code; InputError escapes to main, which reports it.
  virtual int run() = 0;
};

std::vector<std::unique_ptr<Command>> makeCommands();

}  // namespace mamp::cli
