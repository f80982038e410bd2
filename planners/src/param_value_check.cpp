#include "mamp/planners/param_value_check.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace mamp::planners {

namespace {

std::optional<double> wholeNumber(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text) {
    if (c == separator) {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

bool looksIntegral(const std::string& text) {
  return text.find_first_of(".eE") == std::string::npos;
}

}  // namespace

std::optional<std::string> paramValueProblem(const std::string& rangeSuggestion,
                                             const std::string& value) {
  if (rangeSuggestion == "0,1") {
    std::string word = value;
    std::transform(word.begin(), word.end(), word.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (word == "0" || word == "1" || word == "true" || word == "false") return std::nullopt;
    return std::string("expected 0, 1, true or false");
  }
  const std::vector<std::string> parts = split(rangeSuggestion, ':');
  if (parts.size() < 2 || parts.size() > 3) return std::nullopt;
  const auto low = wholeNumber(parts.front());
  const auto high = wholeNumber(parts.back());
  if (!low || !high) return std::nullopt;  // not a numeric range

  const auto number = wholeNumber(value);
  if (!number) return std::string("expected a number");
  const bool integral = std::all_of(parts.begin(), parts.end(), looksIntegral);
  if (integral && (!looksIntegral(value) || *number != std::floor(*number)))
    return std::string("expected a whole number");
  if (*low >= 0.0 && *number < 0.0) return std::string("expected a number of at least 0");
  if (*high <= 1.0 && (*number < *low || *number > *high))
    return "expected a number between " + parts.front() + " and " + parts.back();
  return std::nullopt;
}

}  // namespace mamp::planners
