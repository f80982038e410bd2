// The quick preliminary tests of the paper (section 2) that reject impossible goals before any
// planning: per object, the goal is inside the workspace, collision-free against the obstacles and
// the other objects' goals, and graspable with the other arms at rest. The same is checked of the
// initial placements (feeders), and the arms' rest configurations must be collision-free.
#pragma once

#include <string>
#include <vector>

#include "mamp/core/scene_geometry.h"

namespace mamp {

struct CheckResult {
  std::string subject;  // an object's name, or "arms"
  std::string check;    // e.g. "goal collision-free"
  bool passed = false;
  std::string detail;  // why it failed, or what satisfied it
};

struct CheckReport {
  std::vector<CheckResult> results;

  bool passed() const;
  std::vector<CheckResult> failures() const;
};

/// `reachMargin`: grasp points must lie this far inside an arm's reach, as the arm planning
/// stage asks of every pose of an object's path (transfer_planner.h); pass the collision step.
CheckReport runPreliminaryChecks(const SceneGeometry& geometry, double reachMargin = 0.0);

}  // namespace mamp
