// The manipulation path (paper, section 3): the arm planning stage's output, a series of arm
// motions and the grasp events between them. Transit motions move one arm through free space;
// carry motions move the arms that hold an object along the object's path. Times inside a motion
// start at 0; a Schedule places motions on the plan's clock.
#pragma once

#include <optional>
#include <vector>

#include "mamp/core/grasping.h"
#include "mamp/sequencing/plan.h"

namespace mamp::sequencing {

struct Motion {
  enum class Kind { Transit, Carry };

  Kind kind = Kind::Transit;
  std::vector<int> arms;                        // transit: the one moving arm; carry: the holders
  int object = -1;                              // carry: the object carried
  Grasp grasp;                                  // carry: who holds which grasp point
  std::vector<std::vector<ArmConfig>> configs;  // [waypoint][k]: configuration of arms[k]
  std::vector<Pose2> objectPoses;               // carry: the object's pose per waypoint
  std::vector<double> times;                    // per waypoint, seconds from the motion's start

  double duration() const { return times.empty() ? 0.0 : times.back(); }
  bool movesArm(int arm) const;
  /// Configuration of arms[k] at the motion's end.
  const ArmConfig& finalConfig(std::size_t k) const { return configs.back()[k]; }
};

/// A grasp event between motions (times are assigned by the schedule).
struct GraspEvent {
  EventType type = EventType::Grasp;
  int object = -1;
  std::vector<int> fromArms;                          // arms letting go at this event
  std::vector<int> toArms;                            // arms taking hold at this event
  std::vector<std::pair<int, HeldGrasp>> holdsTaken;  // arm -> grasp point taken at this event
  /// The event happens as the motion before it ends (a release at the end of its carry; a
  /// handoff in the air as the receiver's approach reaches the grasp), rather than as the carry
  /// after it starts (a grasp; a swap, regrasp or handoff after the object was put down).
  bool endsMotion = false;
};

/// One item of the manipulation path: a motion, or an event (which takes no time).
struct PathItem {
  std::optional<Motion> motion;
  std::optional<GraspEvent> event;
};

/// The manipulation of one object: its items in order, arms at rest before and after.
struct ObjectTransfer {
  int object = -1;
  std::vector<PathItem> items;
  std::vector<Grasp> grasps;  // the grasps used, in order
  int handoffs = 0, swaps = 0, regrasps = 0;
};

/// Joint-space durations: every joint moves at most `maxJointSpeed`.
double jointTravelTime(const ArmConfig& from, const ArmConfig& to, double maxJointSpeed);

/// Assigns waypoint times to a motion whose configs are set, at `maxJointSpeed`, each interval as
/// long as its largest joint chord takes: exact for transits (joint interpolation). Carries need
/// the scene: use the overload below.
void timeMotion(Motion& motion, double maxJointSpeed);

/// Assigns waypoint times so that no joint turns faster than `maxJointSpeed` at any instant of
/// the motion as the schedule plays it: transits as above; for carries, whose arms follow inverse
/// kinematics of the interpolated object pose (carryConfigsAt), each interval lasts as long as a
/// bound on the peak joint rate along that path requires, which exceeds the chord's time where
/// the path bends in joint space.
void timeMotion(const Scene& scene, Motion& motion, double maxJointSpeed);

/// The configurations of a carry's arms at fraction `f` of the way from waypoint w to w + 1:
/// inverse kinematics on each hold's elbow branch at the interpolated object pose, so that every
/// holder's wrist stays exactly on its grasp point (joint interpolation where IK fails).
std::vector<ArmConfig> carryConfigsAt(const Scene& scene, const Motion& motion, std::size_t w,
                                      double f);
/// The configuration of the carry's k-th holder alone, as carryConfigsAt computes it.
ArmConfig carryConfigAt(const Scene& scene, const Motion& motion, std::size_t w, double f,
                        std::size_t k);

}  // namespace mamp::sequencing
