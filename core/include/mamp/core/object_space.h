// The object state space shared by every planner: SE(2) bounded by the workspace, and its validity
// checker: the object inside the workspace and clear of obstacles and of the objects that the
// caller holds still (the "world"). Extra predicates (e.g. graspability) compose onto it.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "mamp/core/rigid_body_workspace.h"
#include "mamp/core/scene_geometry.h"

namespace mamp {

/// SE(2) whose interpolation never leaves the space's bounds: OMPL's SO(2) interpolation across
/// the wrap can give exactly +pi, which SO(2)'s bounds [-pi, pi) refuse although it is the
/// orientation -pi (a motion validator would then reject a free motion, and path smoothing would
/// hand the next distance call a state out of bounds). The result is wrapped to -pi.
class ObjectStateSpace : public ompl::base::SE2StateSpace {
 public:
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
};

std::shared_ptr<ompl::base::SE2StateSpace> makeObjectStateSpace(const Aabb2& workspace);

Pose2 poseOf(const ompl::base::State* state);
void setPose(ompl::base::State* state, const Pose2& pose);

/// An extra condition a valid object pose must meet (it must be thread-safe).
using PosePredicate = std::function<bool(const Pose2&)>;

class ObjectValidityChecker : public ompl::base::StateValidityChecker,
                              public RigidBodyWorkspaceProvider {
 public:
  ObjectValidityChecker(ompl::base::SpaceInformation* si, SceneGeometryPtr geometry, int object,
                        std::vector<ObjectPlacement> world);

  /// Valid poses must also satisfy `predicate` (checked after collision, as it is usually dearer).
  void addPredicate(PosePredicate predicate);

  using ompl::base::StateValidityChecker::isValid;  // OMPL's overloads stay visible
  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const Pose2& pose) const;
  /// Collision and workspace only, without the extra predicates.
  bool isCollisionFree(const Pose2& pose) const;

  const RigidBodyWorkspace& rigidBodyWorkspace() const override { return workspaceView_; }
  bool satisfiesConstraints(const Pose2& pose) const override;
  int object() const { return object_; }
  const std::vector<ObjectPlacement>& world() const { return world_; }
  std::uint64_t checkCount() const { return checks_.load(std::memory_order_relaxed); }

 private:
  SceneGeometryPtr geometry_;
  int object_;
  std::vector<ObjectPlacement> world_;
  std::vector<PosePredicate> predicates_;
  RigidBodyWorkspace workspaceView_;
  mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace mamp
