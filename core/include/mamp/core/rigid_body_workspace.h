// What a workspace potential needs to know about a rigid-body query, exposed by the object
// validity checker so that the potential-field planner can build its navigation functions
// without depending on how validity is computed.
#pragma once

#include <vector>

#include "mamp/core/polygon.h"

namespace mamp {

struct RigidBodyWorkspace {
  Aabb2 workspace;
  std::vector<Polygon> staticObstacles;  // world frame: fixed obstacles and objects held still
  Polygon body;                          // the moving body, in its own frame
};

class RigidBodyWorkspaceProvider {
 public:
  virtual ~RigidBodyWorkspaceProvider() = default;
  virtual const RigidBodyWorkspace& rigidBodyWorkspace() const = 0;
};

}  // namespace mamp
