#include "mamp/planners/planner_spec.h"

namespace mamp::planners {

std::string PlannerSpec::describe() const {
  std::string text = type;
  if (params.empty()) return text;
  text += " {";
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) text += ", ";
    text += params[i].key + ": " + params[i].value;
  }
  return text + "}";
}

void PlannerSpec::set(const std::string& key, const std::string& value, SourceLocation at) {
  for (auto& p : params) {
    if (p.key == key) {
      p.value = value;
      p.where = std::move(at);
      return;
    }
  }
  params.push_back({key, value, std::move(at)});
}

}  // namespace mamp::planners
