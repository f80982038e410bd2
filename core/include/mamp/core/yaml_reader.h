// Strict reading of YAML documents: every value is type-checked, every unknown key rejected with
// a suggestion, and every error carries the file, line and column of the offending node.
// Shared by the scene loader, the planner configuration and the benchmark suites.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mamp/core/input_error.h"
#include "mamp/core/math.h"

namespace mamp {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// Parses a whole document; syntax errors become InputError with their position.
  YAML::Node parse(const std::string& text) const;
  /// Reads and parses a file; a missing or unreadable file is an InputError too.
  YAML::Node parseFile() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& problem) const;
  /// Fails at `node` when its scalar, escapes read, is not UTF-8.
  void requireUtf8Scalar(const YAML::Node& node, const std::string& what) const;

  /// Requires a mapping and rejects keys outside `allowed` (suggesting the nearest valid one).
  void expectMapping(const YAML::Node& node, const std::string& what,
                     const std::vector<std::string>& allowed) const;
  void expectSequence(const YAML::Node& node, const std::string& what) const;
  /// The value under `key`; a missing key is reported at the mapping, and errors about an empty
  /// value under it at the key.
  YAML::Node require(const YAML::Node& mapping, const std::string& key,
                     const std::string& what) const;

  double number(const YAML::Node& node, const std::string& what) const;
  double positiveNumber(const YAML::Node& node, const std::string& what) const;
  long long integer(const YAML::Node& node, const std::string& what) const;
  /// An integer from `low` to `high`; anything else is an error naming the range.
  long long integerInRange(const YAML::Node& node, const std::string& what, long long low,
                           long long high) const;
  bool boolean(const YAML::Node& node, const std::string& what) const;
  std::string string(const YAML::Node& node, const std::string& what) const;
  /// A scalar as text, whatever its YAML type (used for planner parameters).
  std::string scalarText(const YAML::Node& node, const std::string& what) const;
  Vec2 point(const YAML::Node& node, const std::string& what) const;
  Pose2 pose(const YAML::Node& node, const std::string& what) const;
  std::vector<Vec2> points(const YAML::Node& node, const std::string& what) const;
  std::vector<double> numbers(const YAML::Node& node, const std::string& what,
                              std::size_t expectedCount) const;

 private:
  std::string file_;
  // Null values handed out by require(), with the position of their key (see fail()).
  mutable std::vector<std::pair<YAML::Node, YAML::Mark>> nullValueKeys_;
};

}  // namespace mamp
