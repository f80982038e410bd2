#include "mamp/core/output_file.h"

#include <unistd.h>

#include <filesystem>

#include "mamp/core/input_error.h"

namespace mamp {

void checkWritableFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError(path, 0, 0, "no file name given for " + what);
  std::error_code error;
  const fs::path file(path);
  if (fs::is_directory(file, error))
    throw InputError(path, 0, 0, "is a directory; expected a name for " + what);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const std::string cannot = "cannot write " + what + ": ";
  if (!fs::exists(folder, error))
    throw InputError(path, 0, 0, cannot + "folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder, error))
    throw InputError(path, 0, 0, cannot + folder.string() + " is not a folder");
  if (fs::exists(file, error)) {
    if (::access(path.c_str(), W_OK) != 0)
      throw InputError(path, 0, 0, cannot + "the file is not writable");
  } else if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw InputError(path, 0, 0, cannot + "folder " + folder.string() + " is not writable");
  }
}

}  // namespace mamp
