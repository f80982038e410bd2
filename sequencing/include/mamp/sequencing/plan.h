// The plan: the whole manipulation sampled in time (format mamp-plan/1, docs/plan-format.md).
// Every frame holds every arm's joints, every object's pose and what each arm holds; frames are
// dense enough that no point of any arm link or object moves more than `maxStep` between two.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mamp/core/scene.h"

namespace mamp::sequencing {

/// What an arm holds: an object and the index of the grasp point (into the object's grasps).
struct HeldGrasp {
  int object = -1;
  int grasp = -1;

  bool operator==(const HeldGrasp& o) const { return object == o.object && grasp == o.grasp; }
  bool operator!=(const HeldGrasp& o) const { return !(*this == o); }
};

struct PlanFrame {
  double t = 0.0;
  std::vector<ArmConfig> arms;                    // one per scene arm
  std::vector<Pose2> objects;                     // one per scene object
  std::vector<std::optional<HeldGrasp>> holding;  // one per scene arm
};

enum class EventType { Grasp, Release, Handoff, Swap, Regrasp };

const char* toString(EventType type);
std::optional<EventType> eventTypeFromString(const std::string& text);

struct PlanEvent {
  double t = 0.0;
  EventType type = EventType::Grasp;
  int object = -1;
  std::vector<int> fromArms;  // arms letting go (release, handoff, swap, regrasp)
  std::vector<int> toArms;    // arms taking hold (grasp, handoff, swap, regrasp)
};

struct Plan {
  std::string scene;
  std::vector<int> sequence;  // object indices in manipulation order
  double makespan = 0.0;
  double maxStep = 0.0;
  double maxJointSpeed = 0.0;  // rad/s, the bound every joint keeps between frames; 0: not given
  std::vector<PlanEvent> events;
  std::vector<PlanFrame> frames;
  nlohmann::json stats = nlohmann::json::object();
};

}  // namespace mamp::sequencing
