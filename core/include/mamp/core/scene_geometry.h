// A scene with its collision shapes built once, and the placement tests every later stage asks:
// is an object inside the workspace, clear of the obstacles, clear of another object; do two
// arms collide. Objects never collide with arms (the arms move in a plane above them).
//
// Every test keeps a clearance c: a moving object stays c away from obstacles, other objects and
// the workspace's walls; two arms' links stay 2c apart. Motions are checked at states no point of
// any body travels more than the collision step s apart. With c = s/2, a body moving among still
// ones that is clear at two consecutive checked states is clear all the way between them (each of
// its points stays within s/2 of where it was or will be), and two bodies moving at once need twice
// that, which is why arms (which may move together) keep 2c. Checked paths are thus collision-free
// in continuous time, not only at their samples. Two objects moving at once are tested with
// objectsCollide(..., bothMoving = true).
#pragma once

#include <memory>
#include <vector>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/collision.h"
#include "mamp/core/scene.h"

namespace mamp {

/// An object fixed at a pose: part of the "world" a query holds still.
struct ObjectPlacement {
  int object = -1;
  Pose2 pose;
};

class SceneGeometry {
 public:
  /// `clearance` < 0: half the default collision step (see defaultClearance).
  explicit SceneGeometry(Scene scene, double clearance = -1.0);

  const Scene& scene() const { return scene_; }
  double clearance() const { return clearance_; }
  /// The object's own outline (what the plan shows and the validator checks).
  const CollisionShape& objectShape(int object) const { return objectShapes_[object]; }
  /// The outline grown by the clearance, which the placement tests use.
  const CollisionShape& clearanceShape(int object) const { return clearanceShapes_[object]; }
  const CollisionShape& obstacleShape(int obstacle) const { return obstacleShapes_[obstacle]; }

  bool insideWorkspace(int object, const Pose2& pose) const;
  /// Index of the first obstacle the object overlaps at `pose`, or -1.
  int firstObstacleHit(int object, const Pose2& pose) const;
  /// `bothMoving`: both objects move at the same time, so they keep 2c instead of c.
  bool objectsCollide(int a, const Pose2& poseA, int b, const Pose2& poseB,
                      bool bothMoving = false) const;
  /// Index into `world` of the first placed object hit, or -1.
  int firstPlacementHit(int object, const Pose2& pose,
                        const std::vector<ObjectPlacement>& world) const;

  /// Inside the workspace, clear of every obstacle and of every placement in `world`.
  bool objectPlacementFree(int object, const Pose2& pose,
                           const std::vector<ObjectPlacement>& world) const;

  bool armsCollide(int a, const ArmConfig& qa, int b, const ArmConfig& qb) const;
  /// The same from the arms' forward kinematics, already computed.
  bool armsCollide(int a, const ArmPose& pa, int b, const ArmPose& pb) const;
  /// How far apart the arms' links are beyond the 2c they keep (armsCollide is this <= 0);
  /// infinity for arms that can never meet.
  double armsSeparation(int a, const ArmPose& pa, int b, const ArmPose& pb) const;
  /// False when arms a and b stand too far apart for their links ever to meet.
  bool armsMayMeet(int a, int b) const;
  /// Index of the first other arm (configurations in `arms`, one per scene arm) that arm `a` at
  /// `qa` collides with, or -1. Arms flagged in `ignore` (if given) are skipped.
  int firstArmHit(int a, const ArmConfig& qa, const std::vector<ArmConfig>& arms,
                  const std::vector<bool>* ignore = nullptr) const;

  /// Rest configurations of every arm.
  std::vector<ArmConfig> restConfigs() const;

 private:
  Scene scene_;
  double clearance_;
  std::vector<CollisionShape> objectShapes_;
  std::vector<CollisionShape> clearanceShapes_;
  std::vector<CollisionShape> obstacleShapes_;
  std::vector<Aabb2> obstacleBounds_;
};

using SceneGeometryPtr = std::shared_ptr<const SceneGeometry>;

/// Half of 1 % of the workspace's shorter side: half the default collision step.
double defaultClearance(const Aabb2& workspace);

}  // namespace mamp
