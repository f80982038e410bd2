// Where the tests find the bundled scenes and the mamp program, and a helper to run it.
#pragma once

#include <string>

namespace mamp::test {

/// Absolute path of a file in the source tree, e.g. sourcePath("scenes/koga1992.yaml").
std::string sourcePath(const std::string& relative);

/// Path of a test plugin built in tests/plugins, e.g. testPlugin("mamp_astar") for
/// .../libmamp_astar.so.
std::string testPlugin(const std::string& name);

/// A fresh temporary directory for the calling test.
std::string temporaryDirectory();

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr, interleaved
};

/// Runs the mamp program with `arguments` (passed to the shell as written).
CommandResult runMamp(const std::string& arguments);

}  // namespace mamp::test
