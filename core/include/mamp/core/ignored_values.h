// A validity checker may declare values of the state (in OMPL's copyToReals order) that can never
// change its answer, so that a grid planner checks one cell for all cells differing only there:
// an arm's wrist joint moves no link, so arm-arm validity ignores q3.
#pragma once

#include <vector>

namespace mamp {

class IgnoredValues {
 public:
  virtual ~IgnoredValues() = default;
  /// One flag per real value of a state: true when validity does not depend on it.
  virtual std::vector<bool> ignoredValues() const = 0;
};

}  // namespace mamp
