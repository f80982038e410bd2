// Errors in user input (scene files, configuration files, command-line values). Each names the
// file, the place in it, and the problem; the command-line program maps them to exit code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mamp {

class InputError : public std::runtime_error {
 public:
  /// `line` and `column` are 1-based; 0 means the place is the whole file (or not a file).
  InputError(std::string file, int line, int column, std::string problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string problem_;
};

/// The closest candidate to `word` by edit distance, or "" when none is plausibly a typo of it.
std::string nearestName(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace mamp
