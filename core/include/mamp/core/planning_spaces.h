// The single place that builds an OMPL SpaceInformation for a mamp query: state space, validity
// checker, motion validator and its resolution. Two runs that differ only in the planner name get
// identical spaces from here, which is what makes planner comparisons fair.
#pragma once

#include <ompl/base/SpaceInformation.h>

#include "mamp/core/object_space.h"
#include "mamp/core/scene_geometry.h"

namespace mamp {

struct SpaceSettings {
  /// Longest distance any point of a moving body travels between two checked states (0: 1 % of
  /// the workspace's shorter side).
  double collisionStep = 0.0;
};

double defaultCollisionStep(const Aabb2& workspace);
double resolvedCollisionStep(const SpaceSettings& settings, const Aabb2& workspace);

/// Object-only query: the object moves alone among the obstacles and the objects of `world`.
ompl::base::SpaceInformationPtr makeObjectSpaceInformation(
    SceneGeometryPtr geometry, int object, std::vector<ObjectPlacement> world,
    const SpaceSettings& settings, std::vector<PosePredicate> predicates = {});

/// Arm transit query: arm `arm` moves, every other arm stays at its entry in `arms`.
ompl::base::SpaceInformationPtr makeArmSpaceInformation(SceneGeometryPtr geometry, int arm,
                                                        std::vector<ArmConfig> arms,
                                                        const SpaceSettings& settings);

}  // namespace mamp
