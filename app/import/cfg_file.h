// The INI syntax of OMPL.app's problem files, as boost::program_options' config-file parser reads
// them: `[section]` headers, `key = value` lines (surrounding spaces trimmed, the value may be
// empty), `#` starts a comment anywhere on a line. Keys may repeat: OMPL.app's [planner] lists one
// planner per `name=` line and repeats names for several instances. What the keys mean is
// omplapp_cfg.h's business.
#pragma once

#include <string>
#include <vector>

namespace mamp::import {

struct CfgEntry {
  std::string section;  // "" before the first header
  std::string key;
  std::string value;
  int line = 0;
};

struct CfgSection {
  std::string name;
  int line = 0;
};

struct CfgFile {
  std::string path;
  std::vector<CfgEntry> entries;     // in file order
  std::vector<CfgSection> sections;  // headers in file order (a repeated header appears twice)
};

/// Reads the file. A missing or unreadable file, a malformed header or a line that is neither a
/// header nor `key = value` is an InputError at the file and line.
CfgFile readCfgFile(const std::string& path);

}  // namespace mamp::import
