#include "import/cfg_file.h"

#include <filesystem>
#include <fstream>

#include "mamp/core/input_error.h"
#include "mamp/core/utf8_text.h"

namespace mamp::import {

namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

}  // namespace

CfgFile readCfgFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(
        path, 0, 0,
        fs::exists(path, ec) ? "not a regular file" : "no such file (expected an OMPL.app .cfg)");
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the file for reading");
  CfgFile file;
  file.path = path;
  std::string section, raw;
  for (int lineNumber = 1; std::getline(in, raw); ++lineNumber) {
    requireUtf8(raw, path, lineNumber);
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || trim(line.substr(1, line.size() - 2)).empty())
        throw InputError(path, lineNumber, 1,
                         "malformed section header '" + line + "': expected [name]");
      section = trim(line.substr(1, line.size() - 2));
      file.sections.push_back({section, lineNumber});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw InputError(path, lineNumber, 1, "'" + line + "': expected key = value");
    const std::string key = trim(line.substr(0, eq));
    if (key.empty())
      throw InputError(path, lineNumber, 1, "a value without a key: expected key = value");
    file.entries.push_back({section, key, trim(line.substr(eq + 1)), lineNumber});
  }
  if (in.bad()) throw InputError(path, 0, 0, "cannot read the file");
  return file;
}

}  // namespace mamp::import
