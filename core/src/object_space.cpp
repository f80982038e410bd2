#include "mamp/core/object_space.h"

#include <ompl/base/SpaceInformation.h>

namespace mamp {

namespace ob = ompl::base;

void ObjectStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                   ob::State* state) const {
  ob::SE2StateSpace::interpolate(from, to, t, state);
  auto* s = state->as<StateType>();
  if (s->getYaw() >= kPi) s->setYaw(s->getYaw() - kTwoPi);
}

std::shared_ptr<ob::SE2StateSpace> makeObjectStateSpace(const Aabb2& workspace) {
  auto space = std::make_shared<ObjectStateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, workspace.min.x());
  bounds.setHigh(0, workspace.max.x());
  bounds.setLow(1, workspace.min.y());
  bounds.setHigh(1, workspace.max.y());
  space->setBounds(bounds);
  return space;
}

Pose2 poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

void setPose(ob::State* state, const Pose2& pose) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(pose.x, pose.y);
  s->setYaw(wrapAngle(pose.theta));
}

ObjectValidityChecker::ObjectValidityChecker(ob::SpaceInformation* si, SceneGeometryPtr geometry,
                                             int object, std::vector<ObjectPlacement> world)
    : ob::StateValidityChecker(si),
      geometry_(std::move(geometry)),
      object_(object),
      world_(std::move(world)) {
  const Scene& scene = geometry_->scene();
  workspaceView_.workspace = scene.workspace;
  for (const auto& obstacle : scene.obstacles)
    workspaceView_.staticObstacles.push_back(obstacle.polygon);
  workspaceView_.fixedObstacleCount = workspaceView_.staticObstacles.size();
  for (const auto& placed : world_)
    if (placed.object != object_)
      workspaceView_.staticObstacles.push_back(
          transformed(scene.objects[placed.object].polygon, placed.pose));
  workspaceView_.body = scene.objects[object_].polygon;
  workspaceView_.checkedBody = geometry_->clearanceShape(object_).polygon();
}

void ObjectValidityChecker::addPredicate(PosePredicate predicate) {
  predicates_.push_back(std::move(predicate));
  workspaceView_.hasConstraints = true;
}

bool ObjectValidityChecker::satisfiesConstraints(const Pose2& pose) const {
  for (const auto& predicate : predicates_)
    if (!predicate(pose)) return false;
  return true;
}

bool ObjectValidityChecker::isCollisionFree(const Pose2& pose) const {
  return geometry_->objectPlacementFree(object_, pose, world_);
}

bool ObjectValidityChecker::isValid(const Pose2& pose) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  return isCollisionFree(pose) && satisfiesConstraints(pose);
}

bool ObjectValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && isValid(poseOf(state));
}

}  // namespace mamp
