// OMPL sets planner parameters by streaming text into the member: "64abc" becomes 64 and "-5"
// wraps around for unsigned ones. This reads the parameter's range suggestion ("0,1" for a flag,
// "lo:step:hi" or "lo:hi" for a number) and checks the text before OMPL sees it.
#pragma once

#include <optional>
#include <string>

namespace mamp::planners {

/// What is wrong with `value` for a parameter whose range suggestion is `rangeSuggestion`, or
/// nothing when it is acceptable (or the suggestion says nothing checkable, e.g. a name list).
/// Flags take 0, 1, true or false; numbers must be complete and finite, whole where the range is
/// whole, not negative where the range starts at 0 or above, and within it where it ends at or
/// below 1 (biases and fractions).
std::optional<std::string> paramValueProblem(const std::string& rangeSuggestion,
                                             const std::string& value);

}  // namespace mamp::planners
