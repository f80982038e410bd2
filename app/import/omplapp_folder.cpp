#include "import/omplapp_folder.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "import/cfg_file.h"
#include "import/omplapp_import.h"
#include "import/omplapp_path.h"

namespace mamp::import {

namespace {

namespace fs = std::filesystem;

std::string message(const InputError& e) {
  return e.what();  // "file:line:col: error: problem"
}

/// The robot the cfg names, read directly so that refused and broken problems show it too.
std::string robotOf(const std::string& cfg) {
  try {
    for (const auto& entry : readCfgFile(cfg).entries)
      if (entry.section == "problem" && entry.key == "robot") return entry.value;
  } catch (const InputError&) {
  }
  return "";
}

void replayBeside(const fs::path& cfg, const ImportResult& imported, FolderRow& row) {
  const fs::path path = fs::path(cfg).replace_extension(".path");
  if (!fs::exists(path)) return;
  row.hasPath = true;
  try {
    const PathReplay replay =
        replayPath(imported.scene, imported.problem.volume, readOmplAppPath(path.string()));
    row.pathClear = replay.clear();
    row.replay = replay.summary();
    if (!replay.clear()) row.replay += "; first: " + replay.violations.front().describe();
  } catch (const InputError& e) {
    row.replay = "unreadable: " + e.problem();
    row.messages.push_back(message(e));
  }
}

FolderRow importOne(const fs::path& cfg, const fs::path& outDir) {
  FolderRow row;
  row.problem = cfg.filename().string();
  row.robot = robotOf(cfg.string());
  const std::string scene = (outDir / (cfg.stem().string() + ".yaml")).string();
  try {
    const ImportResult imported = importOmplApp(cfg.string(), scene);
    row.scene = scene;
    for (const auto& w : imported.warnings) {
      row.reason += (row.reason.empty() ? "" : "; ") + w.text;
      row.messages.push_back(cfg.string() + (w.line > 0 ? ":" + std::to_string(w.line) : "") +
                             ": warning: " + w.text);
    }
    replayBeside(cfg, imported, row);
  } catch (const NotPlanarProblem& e) {
    row.status = FolderRow::Status::Skipped;
    row.reason = e.problem();
  } catch (const InputError& e) {
    row.status = FolderRow::Status::Failed;
    row.reason = e.problem();
    row.messages.push_back(message(e));
  } catch (const std::exception& e) {  // whatever breaks one problem must not stop the others
    row.status = FolderRow::Status::Failed;
    row.reason = std::string("unexpected error: ") + e.what();
    row.messages.push_back(cfg.string() + ": error: " + row.reason);
  }
  return row;
}

/// Table cells stay on one line and keep the table's columns.
std::string cell(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '|') c = c == '|' ? '/' : ' ';
  return text;
}

}  // namespace

const char* FolderRow::statusName(Status status) {
  switch (status) {
    case Status::Imported:
      return "imported";
    case Status::Skipped:
      return "skipped";
    case Status::Failed:
      return "failed";
  }
  return "";
}

int FolderImport::exitCode() const {
  bool unclear = false;
  for (const auto& row : rows) {
    if (row.status == FolderRow::Status::Failed) return 2;
    unclear = unclear || (row.hasPath && !row.pathClear);
  }
  return unclear ? 4 : 0;
}

std::string FolderImport::table() const {
  std::ostringstream out;
  out << "| problem | robot | status | reason | replay |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& row : rows)
    out << "| " << cell(row.problem) << " | " << cell(row.robot) << " | "
        << FolderRow::statusName(row.status) << " | " << cell(row.reason) << " | "
        << cell(row.hasPath ? row.replay : "no .path") << " |\n";
  return out.str();
}

FolderImport importOmplAppFolder(const std::string& dir, const std::string& outDir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir, 0, 0, fs::exists(dir, ec) ? "not a folder" : "no such folder");
  fs::create_directories(outDir, ec);
  if (ec || !fs::is_directory(outDir))
    throw InputError(outDir, 0, 0,
                     "cannot create the output folder" + (ec ? " (" + ec.message() + ")" : ""));
  std::vector<fs::path> cfgs;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".cfg") cfgs.push_back(entry.path());
  if (ec) throw InputError(dir, 0, 0, "cannot read the folder (" + ec.message() + ")");
  if (cfgs.empty()) throw InputError(dir, 0, 0, "no .cfg files (OMPL.app problems) in the folder");
  std::sort(cfgs.begin(), cfgs.end());
  FolderImport result;
  for (const auto& cfg : cfgs) result.rows.push_back(importOne(cfg, outDir));
  return result;
}

}  // namespace mamp::import
