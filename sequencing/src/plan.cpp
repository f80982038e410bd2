#include "mamp/sequencing/plan.h"

namespace mamp::sequencing {

namespace {
constexpr std::pair<EventType, const char*> kEventNames[] = {{EventType::Grasp, "grasp"},
                                                             {EventType::Release, "release"},
                                                             {EventType::Handoff, "handoff"},
                                                             {EventType::Swap, "swap"},
                                                             {EventType::Regrasp, "regrasp"}};
}

const char* toString(EventType type) {
  for (const auto& [t, name] : kEventNames)
    if (t == type) return name;
  return "unknown";
}

std::optional<EventType> eventTypeFromString(const std::string& text) {
  for (const auto& [t, name] : kEventNames)
    if (text == name) return t;
  return std::nullopt;
}

}  // namespace mamp::sequencing
