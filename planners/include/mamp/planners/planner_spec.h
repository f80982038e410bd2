// A planner named by configuration: its registry name and its parameters as text, each remembering
// where it was written so that a bad one is reported at its place.
#pragma once

#include <string>
#include <vector>

namespace mamp::planners {

struct SourceLocation {
  SourceLocation() = default;
  SourceLocation(std::string file, int line = 0, int column = 0)
      : file(std::move(file)), line(line), column(column) {}

  std::string file;  // a file, or a command-line option such as "--param"
  int line = 0;      // 1-based; 0 when not in a file
  int column = 0;
};

struct ParamSetting {
  std::string key;
  std::string value;
  SourceLocation where;
};

struct PlannerSpec {
  PlannerSpec() = default;
  explicit PlannerSpec(std::string type, SourceLocation where = {},
                       std::vector<ParamSetting> params = {})
      : type(std::move(type)), where(std::move(where)), params(std::move(params)) {}

  std::string type = "pf";
  SourceLocation where;
  std::vector<ParamSetting> params;

  /// "RRTConnect {range: 0.5}".
  std::string describe() const;
  /// Sets (or replaces) a parameter.
  void set(const std::string& key, const std::string& value, SourceLocation where = {});
};

}  // namespace mamp::planners
