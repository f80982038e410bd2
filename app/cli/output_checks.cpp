#include "cli/output_checks.h"

#include <unistd.h>

#include <filesystem>

#include "mamp/core/input_error.h"

namespace mamp::cli {

namespace fs = std::filesystem;

void checkOutputFile(const std::string& path, const std::string& option,
                     const std::vector<std::string>& extensions) {
  const auto fail = [&](const std::string& problem) {
    throw InputError(option, 0, 0, "'" + path + "': " + problem);
  };
  if (path.empty()) fail("expected a file name");
  if (!extensions.empty()) {
    const std::string extension = fs::path(path).extension().string();
    bool known = false;
    std::string list;
    for (const auto& e : extensions) {
      known = known || e == extension;
      list += (list.empty() ? "" : " or ") + e;
    }
    if (!known) fail("expected a file name ending in " + list);
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail("is a directory; expected a file name");
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder, ec)) fail("the folder " + folder.string() + " does not exist");
  if (access(folder.c_str(), W_OK) != 0) fail("the folder " + folder.string() + " is not writable");
  if (fs::exists(path, ec) && access(path.c_str(), W_OK) != 0) fail("the file is not writable");
}

}  // namespace mamp::cli
