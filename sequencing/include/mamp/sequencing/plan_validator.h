// The plan validator: an independent check that a plan is executable in its scene (the rules are
// in docs/plan-format.md). It deliberately shares no code with the planner's collision path (FCL,
// SceneGeometry, graspConfiguration): geometry is checked with the exact Boost.Geometry
// predicates of mamp::exact and the kinematics of arm_kinematics.h only. It checks every frame and
// the joint-space / SE(2) interpolation between consecutive frames.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "mamp/core/scene.h"
#include "mamp/sequencing/plan.h"

namespace mamp::sequencing {

enum class ViolationKind {
  MalformedPlan,            // the plan does not fit the scene (counts, indices, max_step)
  Sequence,                 // the sequence does not list every object exactly once
  FrameTiming,              // no frames, times not strictly increasing, not from 0 to makespan
  EventOrder,               // events not sorted by time or outside [0, makespan]
  InitialPose,              // the first frame does not have an object at its initial pose
  FinalPose,                // the last frame does not have an object at its goal
  FinalArmState,            // the last frame has an arm away from rest, or still holding
  OutsideWorkspace,         // an object (partly) outside the workspace bounds
  ObjectObstacleCollision,  // an object touches or overlaps an obstacle
  ObjectObjectCollision,    // two objects touch or overlap
  ArmArmCollision,          // link capsules of two arms touch or overlap
  WristOffGrasp,            // a holding arm's wrist is not on its grasp point
  GripRotation,             // object angle minus wrist angle changes while held
  UnheldMotion,             // an object moves while not held, or while its holders change
  TooFewHolders,            // an object moves held by fewer arms than it requires
  HoldConflict,             // more holders than required, or two arms on one grasp point
  FrameDensity,             // some point moves more than max_step between consecutive frames
  JointSpeed,               // a joint turns faster than the plan's max_joint_speed
  MissingEvent,             // what an arm holds changes with no event naming it
};

inline constexpr std::size_t kViolationKindCount = 19;

/// The kind as printed: "arm-arm collision", "frame density", ...
const char* toString(ViolationKind kind);

struct Violation {
  double t = 0.0;     // when it starts
  double tEnd = 0.0;  // when it was last seen (== t for a single occurrence)
  ViolationKind kind = ViolationKind::MalformedPlan;
  std::vector<std::string> bodies;  // names of the arms, objects, obstacles involved
  std::string message;              // what is wrong, at its first occurrence
  int frame = -1;                   // the frame (or the first frame of the interval), or -1
  std::size_t occurrences = 1;      // checked states it covers (consecutive ones are merged)
};

/// "t=12.30  arm-arm collision  ARM_1 / ARM_2: link capsules overlap ... (until t=13.05)".
std::string formatViolation(const Violation& violation);

struct ValidationOptions {
  double positionTolerance = 1e-6;  // wrist on grasp point, poses: times the workspace size
  double angleTolerance = 1e-6;     // grip angle, poses, rest configurations (radians)
  double motionTolerance = 1e-9;    // a pose changing by more than this moves; also time slack
  double stepSlack = 1e-9;          // allowance on max_step in the density check
  double speedSlack = 1e-9;         // relative allowance on max_joint_speed
  /// Between frames, nothing moves more than this times min(max_step, 1 % of the workspace's
  /// shorter side) from one checked state to the next.
  double substepFraction = 0.25;
  int maxSubsteps = 10000;           // per frame interval, for grossly sparse plans
  std::size_t maxViolations = 1000;  // kept in the report (the counts stay complete); 0: all
};

struct ValidationReport {
  std::vector<Violation> violations;  // sorted by time; at most options.maxViolations
  std::size_t total = 0;              // violations found, including those not kept
  std::array<std::size_t, kViolationKindCount> perKind{};
  std::size_t framesChecked = 0;
  std::size_t statesChecked = 0;  // frames plus interpolated states

  bool valid() const { return total == 0; }
  std::size_t count(ViolationKind kind) const { return perKind[static_cast<std::size_t>(kind)]; }
  /// The kinds found, in enum order.
  std::vector<ViolationKind> kinds() const;
  /// "3 violations: 2 arm-arm collision, 1 missing event", or "no violations".
  std::string summary() const;
};

ValidationReport validatePlan(const Scene& scene, const Plan& plan,
                              const ValidationOptions& options = {});

/// The checks of validatePlan that look at frames and at the intervals between consecutive frames
/// only, for a stretch of a plan (`stretch.frames` a run of consecutive frames, its events and
/// bounds those of the whole plan): not the sequence, not the timing from 0 to the makespan, not
/// the first and last states. For checking a change to a valid plan that touches only these
/// frames. (The grip angle of a hold that began before the stretch is measured from its first
/// frame.)
ValidationReport validateFrames(const Scene& scene, const Plan& stretch,
                                const ValidationOptions& options = {});

}  // namespace mamp::sequencing
