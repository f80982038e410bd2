// What every check of the validator reads: the scene, the plan, the options and the tolerances
// derived from them, the bodies at every frame, the usable events by time, and the log the
// checks write their findings to.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mamp/core/scene.h"
#include "mamp/sequencing/plan.h"
#include "mamp/sequencing/plan_validator.h"
#include "validation/body_states.h"
#include "validation/violation_log.h"

namespace mamp::sequencing::validation {

struct ValidationContext {
  ValidationContext(const Scene& scene, const Plan& plan, const ValidationOptions& options);

  const Scene& scene;
  const Plan& plan;
  const ValidationOptions& options;
  ViolationLog log;

  double positionTolerance = 0.0;  // options.positionTolerance times the workspace size
  double timeTolerance = 0.0;      // options.motionTolerance times max(1, makespan)
  double sampleStep = 0.0;    // between frames: checked states at most substepFraction * this apart
  bool densityUsable = true;  // max_step is a positive number
  // A gap the float separating-axis filter must exceed, beyond its own rounding, before it spares
  // the exact test: far below any tolerance.
  double separationMargin = 0.0;
  std::vector<Aabb2> obstacleBoxes;  // per obstacle
  std::vector<double> objectRadii;   // per object, around its frame origin

  std::vector<char> eventUsable;  // per event: its indices and time can be used
  std::vector<int> sortedEvents;  // indices of usable events, by time

  std::vector<std::vector<ArmState>> armStates;        // [frame][arm]
  std::vector<std::vector<ObjectState>> objectStates;  // [frame][object]

  // Storage the interval checks reuse from one interval to the next.
  struct IntervalScratch {
    std::vector<char> movingArms, movingObjects;
    std::vector<ArmState> arms;
    std::vector<ObjectState> objects;
    StateView view;
  } intervalScratch;

  std::size_t framesChecked = 0;
  std::size_t statesChecked = 0;  // frames plus interpolated states

  const std::string& armName(int arm) const { return scene.arms[arm].name; }
  const std::string& objectName(int object) const { return scene.objects[object].name; }

  /// Fills armStates and objectStates for every frame (a body that has not moved since the last
  /// frame is copied, not computed again).
  void computeFrameStates();
};

/// Numbers in messages: 6 significant digits.
std::string num(double value);

}  // namespace mamp::sequencing::validation
