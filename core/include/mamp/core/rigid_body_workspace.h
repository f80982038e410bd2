// What a planner may know about a rigid-body query beyond isValid and checkMotion, exposed by the
// object validity checker: the workspace potential builds its navigation functions from it, and
// the potential-field planner its certified configuration space. docs/benchmarks.md states this.
#pragma once

#include <vector>

#include "mamp/core/polygon.h"

namespace mamp {

struct RigidBodyWorkspace {
  Aabb2 workspace;
  /// World frame: first the scene's fixed obstacles, then the objects held still, one each.
  std::vector<Polygon> staticObstacles;
  std::size_t fixedObstacleCount = 0;
  Polygon body;  // the moving body, in its own frame
  /// The outline the checker tests, in the body frame: the body grown by the clearance. A pose is
  /// collision-free exactly when this outline lies inside the workspace and meets no obstacle.
  Polygon checkedBody;
  /// The checker has conditions beyond collision (graspability, for example).
  bool hasConstraints = false;
};

class RigidBodyWorkspaceProvider {
 public:
  virtual ~RigidBodyWorkspaceProvider() = default;
  virtual const RigidBodyWorkspace& rigidBodyWorkspace() const = 0;
  /// The checker's conditions beyond collision at `pose` (true when there are none).
  virtual bool satisfiesConstraints(const Pose2& pose) const = 0;
};

}  // namespace mamp
