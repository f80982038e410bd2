// Grasps and graspability (paper, sections 2 and 5). An arm grasps an object by putting its wrist
// on one of the object's grasp points; while held, the object's angle equals the wrist angle
// (the grip offset is zero by convention, docs/scene-format.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/scene_geometry.h"

namespace mamp {

/// One arm holding one grasp point, on one elbow branch.
struct ArmHold {
  int arm = -1;
  int graspPoint = -1;
  ElbowBranch branch = ElbowBranch::Positive;

  bool operator==(const ArmHold& o) const {
    return arm == o.arm && graspPoint == o.graspPoint && branch == o.branch;
  }
  bool operator!=(const ArmHold& o) const { return !(*this == o); }
};

/// A grasp of an object: one hold per required arm, on distinct arms and distinct grasp points.
struct Grasp {
  std::vector<ArmHold> holds;

  bool operator==(const Grasp& o) const { return holds == o.holds; }
  bool operator!=(const Grasp& o) const { return !(*this == o); }
  bool usesArm(int arm) const;
};

/// "ARM_1@g0/positive + ARM_2@g1/negative".
std::string describe(const Scene& scene, const Grasp& grasp);

/// Every grasp the object admits, in a fixed order: arms in scene order, then grasp points, then
/// branches. Two-arm grasps list the arms in increasing index; the assignment of points varies.
std::vector<Grasp> candidateGrasps(const Scene& scene, int object);

/// The joint angles that hold `graspPoint` of the object placed at `pose`, or nothing if the arm
/// cannot reach it.
std::optional<ArmConfig> holdConfiguration(const Scene& scene, int object, const Pose2& pose,
                                           const ArmHold& hold);

/// The pose of an object held at `graspPoint` by an arm at `q`.
Pose2 heldObjectPose(const Arm& arm, const ArmConfig& q, const Vec2& graspPoint);

/// The arm configurations (in hold order) realising `grasp` with the object at `pose`, when every
/// arm reaches and no arm collides with another: neither the holding arms with each other nor
/// with the other arms, which stay at their configurations in `arms` (one per scene arm).
/// With `reachMargin` > 0, every grasp point must also lie that far inside its arm's reach
/// (annulus), so that the grasp stays reachable while the object moves that much.
std::optional<std::vector<ArmConfig>> graspConfiguration(const SceneGeometry& geometry, int object,
                                                         const Pose2& pose, const Grasp& grasp,
                                                         const std::vector<ArmConfig>& arms,
                                                         double reachMargin = 0.0);

/// True when some candidate grasp is realisable (see graspConfiguration).
bool isGraspable(const SceneGeometry& geometry, int object, const Pose2& pose,
                 const std::vector<ArmConfig>& arms, double reachMargin = 0.0);

}  // namespace mamp
