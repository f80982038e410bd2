#include "cli/option_checks.h"

#include <cmath>
#include <cstdlib>

namespace mamp::cli {

namespace {

// The number `text` spells, if all of it is one finite number.
bool parseFinite(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

CLI::Validator finiteNumberAtLeast(double lowest, bool inclusive, const std::string& expected) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        if (!parseFinite(text, value) || value < lowest || (!inclusive && value == lowest))
          return "expected " + expected + ", got '" + text + "'";
        return "";
      },
      "NUMBER");
}

}  // namespace

CLI::Validator positiveFiniteNumber() {
  return finiteNumberAtLeast(0.0, false, "a finite number greater than 0");
}

CLI::Validator nonNegativeFiniteNumber() {
  return finiteNumberAtLeast(0.0, true, "a finite number of at least 0");
}

}  // namespace mamp::cli
