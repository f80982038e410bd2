#include "validation/violation_log.h"

#include <algorithm>

namespace mamp::sequencing::validation {

std::string ViolationLog::mergeKey(ViolationKind kind, const std::vector<std::string>& bodies) {
  std::string key = std::to_string(static_cast<int>(kind));
  for (const auto& body : bodies) key += "\x1f" + body;
  return key;
}

void ViolationLog::extend(Open& open, double t, const CheckPoint& where) {
  Violation& v = violations_[open.index];
  v.tEnd = std::max(v.tEnd, t);
  ++v.occurrences;
  if (where.order() > open.last.order()) open.last = where;
}

ValidationReport ViolationLog::finish(std::size_t maxViolations, std::size_t framesChecked,
                                      std::size_t statesChecked) {
  std::stable_sort(violations_.begin(), violations_.end(),
                   [](const Violation& a, const Violation& b) { return a.t < b.t; });
  ValidationReport report;
  report.total = violations_.size();
  for (const auto& v : violations_) ++report.perKind[static_cast<std::size_t>(v.kind)];
  if (maxViolations > 0 && violations_.size() > maxViolations) violations_.resize(maxViolations);
  report.violations = std::move(violations_);
  report.framesChecked = framesChecked;
  report.statesChecked = statesChecked;
  open_.clear();
  return report;
}

}  // namespace mamp::sequencing::validation
