// A schedule places the motions and grasp events of the manipulation path on the plan's clock.
// The sequential schedule runs them one after another, as arm planning produced them; the
// parallelizer moves start times earlier. The schedule answers "where is everything at time t",
// from which the plan's frames are sampled.
#pragma once

#include <vector>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/scene.h"
#include "mamp/sequencing/manipulation_path.h"
#include "mamp/sequencing/plan.h"

namespace mamp::sequencing {

struct ScheduledMotion {
  Motion motion;
  double start = 0.0;
  int id = -1;  // stable across edits of the motion list; events refer to it
  double end() const { return start + motion.duration(); }
};

/// A grasp event rides on a motion: at the end of the motion before it (releases; handoffs in the
/// air, as the receiver arrives) or at the start of the carry after it (grasps, and switches after
/// a put-down), so moving a motion in time moves its events too.
struct ScheduledEvent {
  GraspEvent event;
  int motionId = -1;
  bool atEnd = false;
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
  /// Restarts every motion as soon as the one before it in the list has ended.
  void retimeSequentially();

  std::vector<ScheduledMotion>& motions() { return motions_; }
  const std::vector<ScheduledMotion>& motions() const { return motions_; }
  const std::vector<ScheduledEvent>& events() const { return events_; }
  const ScheduledMotion& motionById(int id) const;
  double eventTime(const ScheduledEvent& event) const;
  double makespan() const;
  /// A fresh id for a motion added by an edit.
  int newMotionId() { return nextId_++; }

  /// Every arm's configuration, every object's pose and what each arm holds at time t (builds a
  /// ScheduleTimeline: for many queries build one yourself).
  WorldState stateAt(double t) const;

  /// The events in the plan file's form, sorted by time.
  std::vector<PlanEvent> planEvents() const;

  const Scene& scene() const { return *scene_; }

 private:
  const Scene* scene_;
  std::vector<ScheduledMotion> motions_;
  std::vector<ScheduledEvent> events_;
  int nextId_ = 0;
};

/// A schedule indexed for fast "state at time t" queries: motions per arm and carries per object
/// sorted by start, events by time. Valid while the schedule is not edited.
class ScheduleTimeline {
 public:
  explicit ScheduleTimeline(const Schedule& schedule);

  /// An arm holds from its grasp event to its release event, both instants included.
  WorldState stateAt(double t) const;
  /// The arms' configurations and the objects' poses at time t (not the holds), into `state`.
  void posesAt(double t, WorldState& state) const;
  ArmConfig armAt(int arm, double t) const;
  Pose2 objectAt(int object, double t) const;
  /// True when some motion moves `arm` at time t (its ends included).
  bool armMovesAt(int arm, double t) const;
  /// True when some carry moves `object` at time t.
  bool objectMovesAt(int object, double t) const;

 private:
  static const ScheduledMotion* latestStarted(const std::vector<const ScheduledMotion*>& motions,
                                              double t);

  const Scene* scene_;
  std::vector<std::vector<const ScheduledMotion*>> armMotions_;
  std::vector<std::vector<const ScheduledMotion*>> objectCarries_;
  std::vector<std::pair<double, const GraspEvent*>> events_;
};

/// Samples the schedule into plan frames so that no point of any arm link or object moves more
/// than `maxStep` between two consecutive frames (bisecting where needed); frames fall on every
/// motion waypoint and every event.
std::vector<PlanFrame> sampleFrames(const Scene& scene, const Schedule& schedule, double maxStep);

/// The frames sampleFrames gives for the stretch [a, b] of the schedule, a the last frame break
/// at or before `from` and b the first at or after `to`: the same frames, bit for bit, as the
/// whole sampling has there.
std::vector<PlanFrame> sampleFrames(const Scene& scene, const Schedule& schedule, double maxStep,
                                    double from, double to);

/// The times every frame sampling includes: 0, the makespan, every motion waypoint and every
/// event, sorted, closer ones than 1e-9 s merged.
std::vector<double> frameBreaks(const Schedule& schedule);

/// The plan of a schedule: its frames (sampleFrames), events, makespan and bounds.
Plan planOf(const Scene& scene, const Schedule& schedule, const std::vector<int>& sequence,
            double maxStep, double maxJointSpeed);

/// Largest displacement of any arm-link or object point between two world states.
double largestDisplacement(const Scene& scene, const WorldState& a, const WorldState& b);
/// The same, given each arm's forward kinematics at a and at b (for callers that bisect: each
/// state is then posed once, not once per interval it bounds).
double largestDisplacement(const Scene& scene, const WorldState& a,
                           const std::vector<ArmPose>& aArms, const WorldState& b,
                           const std::vector<ArmPose>& bArms);

}  // namespace mamp::sequencing
