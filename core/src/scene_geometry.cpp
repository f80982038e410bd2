#include "mamp/core/scene_geometry.h"

#include <algorithm>
#include <limits>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/exact_geometry.h"

namespace mamp {

double defaultClearance(const Aabb2& workspace) {
  return 0.005 * std::min(workspace.width(), workspace.height());
}

SceneGeometry::SceneGeometry(Scene scene, double clearance)
    : scene_(std::move(scene)),
      clearance_(clearance < 0.0 ? defaultClearance(scene_.workspace) : clearance) {
  for (const auto& object : scene_.objects) {
    objectShapes_.emplace_back(object.polygon);
    clearanceShapes_.emplace_back(exact::offsetPolygon(object.polygon, clearance_));
  }
  for (const auto& obstacle : scene_.obstacles) {
    obstacleShapes_.emplace_back(obstacle.polygon);
    obstacleBounds_.push_back(boundingBox(obstacle.polygon));
  }
}

bool SceneGeometry::insideWorkspace(int object, const Pose2& pose) const {
  // A convex box contains a polygon exactly when it contains all its vertices.
  for (const auto& v : clearanceShapes_[object].polygon().vertices)
    if (!scene_.workspace.contains(transformPoint(pose, v))) return false;
  return true;
}

int SceneGeometry::firstObstacleHit(int object, const Pose2& pose) const {
  const CollisionShape& shape = clearanceShapes_[object];
  const Aabb2 bounds = shape.bounds(pose);
  for (std::size_t i = 0; i < obstacleShapes_.size(); ++i) {
    if (!bounds.overlaps(obstacleBounds_[i])) continue;
    if (shapesCollide(shape, pose, obstacleShapes_[i], Pose2{})) return static_cast<int>(i);
  }
  return -1;
}

bool SceneGeometry::objectsCollide(int a, const Pose2& poseA, int b, const Pose2& poseB,
                                   bool bothMoving) const {
  const CollisionShape& shapeA = clearanceShapes_[a];
  const CollisionShape& shapeB = bothMoving ? clearanceShapes_[b] : objectShapes_[b];
  const double reach = shapeA.boundingRadius() + shapeB.boundingRadius();
  if ((poseA.position() - poseB.position()).squaredNorm() > reach * reach) return false;
  return shapesCollide(shapeA, poseA, shapeB, poseB);
}

int SceneGeometry::firstPlacementHit(int object, const Pose2& pose,
                                     const std::vector<ObjectPlacement>& world) const {
  for (std::size_t i = 0; i < world.size(); ++i) {
    if (world[i].object == object) continue;
    if (objectsCollide(object, pose, world[i].object, world[i].pose)) return static_cast<int>(i);
  }
  return -1;
}

bool SceneGeometry::objectPlacementFree(int object, const Pose2& pose,
                                        const std::vector<ObjectPlacement>& world) const {
  return insideWorkspace(object, pose) && firstObstacleHit(object, pose) < 0 &&
         firstPlacementHit(object, pose, world) < 0;
}

bool SceneGeometry::armsCollide(int a, const ArmConfig& qa, int b, const ArmConfig& qb) const {
  if (!armsMayMeet(a, b)) return false;  // before any kinematics
  return armsCollide(a, forwardKinematics(scene_.arms[a], qa), b,
                     forwardKinematics(scene_.arms[b], qb));
}

bool SceneGeometry::armsMayMeet(int a, int b) const {
  const Arm& armA = scene_.arms[a];
  const Arm& armB = scene_.arms[b];
  // Bases farther apart than both reaches plus the link widths can never meet.
  const double reach = armA.link1 + armA.link2 + armB.link1 + armB.link2 +
                       0.5 * (armA.linkWidth + armB.linkWidth) + 2.0 * clearance_;
  return !((armA.base - armB.base).squaredNorm() > reach * reach);
}

bool SceneGeometry::armsCollide(int a, const ArmPose& pa, int b, const ArmPose& pb) const {
  if (!armsMayMeet(a, b)) return false;
  auto linksA = linkCapsules(scene_.arms[a], pa);
  const auto linksB = linkCapsules(scene_.arms[b], pb);
  for (auto& la : linksA) {
    la.radius += 2.0 * clearance_;  // both arms may be moving: they keep 2c
    for (const auto& lb : linksB)
      if (capsulesCollide(la, lb)) return true;
  }
  return false;
}

double SceneGeometry::armsSeparation(int a, const ArmPose& pa, int b, const ArmPose& pb) const {
  if (!armsMayMeet(a, b)) return std::numeric_limits<double>::infinity();
  auto linksA = linkCapsules(scene_.arms[a], pa);
  const auto linksB = linkCapsules(scene_.arms[b], pb);
  double separation = std::numeric_limits<double>::infinity();
  for (auto& la : linksA) {
    la.radius += 2.0 * clearance_;  // as armsCollide
    for (const auto& lb : linksB) separation = std::min(separation, capsuleSeparation(la, lb));
  }
  return separation;
}

int SceneGeometry::firstArmHit(int a, const ArmConfig& qa, const std::vector<ArmConfig>& arms,
                               const std::vector<bool>* ignore) const {
  for (std::size_t b = 0; b < arms.size(); ++b) {
    if (static_cast<int>(b) == a || (ignore && (*ignore)[b])) continue;
    if (armsCollide(a, qa, static_cast<int>(b), arms[b])) return static_cast<int>(b);
  }
  return -1;
}

std::vector<ArmConfig> SceneGeometry::restConfigs() const {
  std::vector<ArmConfig> rest;
  for (const auto& arm : scene_.arms) rest.push_back(arm.rest);
  return rest;
}

}  // namespace mamp
