// Importing every problem of a folder of OMPL.app problems (its resources/2D, say): each `.cfg`
// is imported on its own, whatever happened to the others, and OMPL.app's solution path beside
// it (same stem, `.path`) is replayed in the scene (omplapp_path.h).
#pragma once

#include <string>
#include <vector>

#include "import/omplapp_cfg.h"

namespace mamp::import {

struct FolderRow {
  enum class Status { Imported, Skipped, Failed };
  std::string problem;  // the cfg's file name
  std::string robot;    // the robot mesh's file name, as the cfg names it ("" if unreadable)
  Status status = Status::Imported;
  std::string reason;  // the refusal or the error; the warnings for an imported problem
  std::string scene;   // the scene written (imported problems)
  bool hasPath = false;
  bool pathClear = false;
  std::string replay;                 // the replay's summary, or why the path could not be read
  std::vector<std::string> messages;  // warnings and errors as "file:line: warning: ..."

  static const char* statusName(Status status);
};

struct FolderImport {
  std::vector<FolderRow> rows;  // one per .cfg, in file-name order

  /// 2 when a problem failed (bad input), else 4 when a replay found states that are not
  /// clear, else 0. Skipped (kinodynamic or 3-D) problems are no failure.
  int exitCode() const;
  /// A markdown table: problem, robot, status, reason, replay.
  std::string table() const;
};

/// Imports every `*.cfg` of `dir` into `outDir`/<stem>.yaml (`outDir` is created). A folder
/// that cannot be read or an output folder that cannot be made is an InputError.
FolderImport importOmplAppFolder(const std::string& dir, const std::string& outDir);

}  // namespace mamp::import
