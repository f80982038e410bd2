// Helpers shared by the OMPL.app importer's tests: the hand-made problems in tests/data/omplapp/
// (OMPL.app's own files may not be redistributed) and the checks on InputErrors.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "support/test_paths.h"

namespace mamp::test {

inline std::string omplappData(const std::string& name) {
  return sourcePath("tests/data/omplapp/" + name);
}

inline std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

/// Writes `text` to `dir`/`name` and returns the path.
inline std::string writeFile(const std::string& dir, const std::string& name,
                             const std::string& text) {
  std::ofstream(dir + "/" + name) << text;
  return dir + "/" + name;
}

template <typename Error = InputError, typename F>
Error expectError(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a different error, got: " << e.what();
    return Error("", 0, 0, "");
  }
  ADD_FAILURE() << "expected an error";
  return Error("", 0, 0, "");
}

/// The two OMPL.app problems of the shared folder (../shared/omplapp-2d beside the repository,
/// or MAMP_OMPLAPP_DIR), or "" when it is not there (a fresh clone).
inline std::string sharedOmplAppFolder() {
  if (const char* dir = std::getenv("MAMP_OMPLAPP_DIR")) return dir;
  const std::filesystem::path beside = sourcePath("../shared/omplapp-2d");
  return std::filesystem::exists(beside / "Maze_planar.cfg") ? beside.lexically_normal().string()
                                                             : "";
}

}  // namespace mamp::test
