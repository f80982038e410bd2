#include "cli/output_checks.h"

#include <filesystem>

#include "mamp/core/input_error.h"
#include "mamp/core/output_file.h"

namespace mamp::cli {

void checkOutputFile(const std::string& path, const std::string& option,
                     const std::vector<std::string>& extensions) {
  if (!extensions.empty()) {
    const std::string extension = std::filesystem::path(path).extension().string();
    bool known = false;
    std::string list;
    for (const auto& e : extensions) {
      known = known || e == extension;
      list += (list.empty() ? "" : " or ") + e;
    }
    if (!known)
      throw InputError(option, 0, 0, "'" + path + "': expected a file name ending in " + list);
  }
  checkWritableFile(path, option == "--output" ? "the output file" : "the file");
}

}  // namespace mamp::cli
