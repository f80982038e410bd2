// The validator's record of what it found: violations as they are reported, with consecutive
// occurrences (same kind and bodies at close check points) merged into one violation that
// records when it was last seen; then the report, sorted by time.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mamp/sequencing/plan_validator.h"
#include "validation/check_point.h"

namespace mamp::sequencing::validation {

class ViolationLog {
 public:
  /// Records a violation found at `where`, at time t. `message` is called only when the
  /// violation is new (not merged into one already open), so that messages cost nothing while a
  /// collision lasts.
  template <typename Message>
  void add(ViolationKind kind, double t, const CheckPoint& where, std::vector<std::string> bodies,
           Message&& message) {
    std::string key;
    if (where.merges) {
      key = mergeKey(kind, bodies);
      const auto it = open_.find(key);
      if (it != open_.end() && where.continues(it->second.last)) {
        extend(it->second, t, where);
        return;
      }
    }
    Violation v;
    v.t = t;
    v.tEnd = t;
    v.kind = kind;
    v.bodies = std::move(bodies);
    v.message = message();
    v.frame = where.frame;
    violations_.push_back(std::move(v));
    if (where.merges) open_[key] = {violations_.size() - 1, where};
  }

  /// The report: violations sorted by time, at most `maxViolations` kept (0: all), counts whole.
  ValidationReport finish(std::size_t maxViolations, std::size_t framesChecked,
                          std::size_t statesChecked);

 private:
  struct Open {
    std::size_t index;  // into violations_
    CheckPoint last;    // the latest check point it was seen at
  };

  static std::string mergeKey(ViolationKind kind, const std::vector<std::string>& bodies);
  void extend(Open& open, double t, const CheckPoint& where);

  std::vector<Violation> violations_;
  std::unordered_map<std::string, Open> open_;
};

}  // namespace mamp::sequencing::validation
