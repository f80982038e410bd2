// Checks for command-line values that CLI11's stock ones get wrong: PositiveNumber lets NaN
// through and prints the largest double in its message.
#pragma once

#include <CLI/CLI.hpp>

namespace mamp::cli {

/// A finite number > 0 (e.g. seconds).
CLI::Validator positiveFiniteNumber();
/// A finite number >= 0.
CLI::Validator nonNegativeFiniteNumber();

}  // namespace mamp::cli
