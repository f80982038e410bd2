#include "support/test_paths.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <ompl/util/Console.h>

namespace mamp::test {

namespace {
// OMPL logs at debug level by default; tests only want its warnings and errors.
const bool kQuietOmpl = [] {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  return true;
}();
}  // namespace

std::string sourcePath(const std::string& relative) {
  return std::string(MAMP_SOURCE_DIR) + "/" + relative;
}

std::string testPlugin(const std::string& name) {
  return std::string(MAMP_TEST_PLUGIN_DIR) + "/lib" + name + ".so";
}

std::string temporaryDirectory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "mamp-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
  return pattern;
}

CommandResult runMamp(const std::string& arguments) {
  const std::string command = std::string(MAMP_EXECUTABLE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  CommandResult result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace mamp::test
