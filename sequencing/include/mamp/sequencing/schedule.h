// A schedule places the motions and grasp events of the manipulation path on the plan's clock.
// The sequential schedule runs them one after another, as arm planning produced them; the
// parallelizer moves start times earlier. The schedule answers "where is everything at time t",
// from which the plan's frames are sampled.
#pragma once

#include <vector>

#include "mamp/core/scene.h"
#include "mamp/sequencing/manipulation_path.h"
#include "mamp/sequencing/plan.h"

namespace mamp::sequencing {

struct ScheduledMotion {
  Motion motion;
  double start = 0.0;
  double end() const { return start + motion.duration(); }
};

struct ScheduledEvent {
  GraspEvent event;
  double t = 0.0;
};

/// Everything at one instant.
struct WorldState {
  std::vector<ArmConfig> arms;
  std::vector<Pose2> objects;
  std::vector<std::optional<HeldGrasp>> holding;
};

class Schedule {
 public:
  explicit Schedule(const Scene& scene) : scene_(&scene) {}

  /// Appends an object's items after everything already scheduled.
  void appendSequentially(const ObjectTransfer& transfer);

  std::vector<ScheduledMotion>& motions() { return motions_; }
  const std::vector<ScheduledMotion>& motions() const { return motions_; }
  std::vector<ScheduledEvent>& events() { return events_; }
  const std::vector<ScheduledEvent>& events() const { return events_; }
  double makespan() const;

  /// Every arm's configuration, every object's pose and what each arm holds at time t. An arm
  /// holds from its grasp event to its release event, both instants included.
  WorldState stateAt(double t) const;

  /// The events in the plan file's form, sorted by time.
  std::vector<PlanEvent> planEvents() const;

 private:
  ArmConfig armAt(int arm, double t) const;
  Pose2 objectAt(int object, double t) const;

  const Scene* scene_;
  std::vector<ScheduledMotion> motions_;
  std::vector<ScheduledEvent> events_;
};

/// Samples the schedule into plan frames so that no point of any arm link or object moves more
/// than `maxStep` between two consecutive frames (bisecting where needed); frames fall on every
/// motion waypoint and every event.
std::vector<PlanFrame> sampleFrames(const Scene& scene, const Schedule& schedule, double maxStep);

/// Largest displacement of any arm-link or object point between two world states.
double largestDisplacement(const Scene& scene, const WorldState& a, const WorldState& b);

}  // namespace mamp::sequencing
