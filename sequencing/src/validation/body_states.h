// The bodies at one checked state, in the form the exact geometry tests take: an arm's link
// capsules and the points that bound their motion, an object's polygon in the world frame. Each
// comes with bounding boxes, the cheap filter before every exact test.
#pragma once

#include <array>
#include <vector>

#include "mamp/core/aabb.h"
#include "mamp/core/capsule.h"
#include "mamp/core/polygon.h"
#include "mamp/core/scene.h"

namespace mamp::sequencing::validation {

struct ArmState {
  Vec2 elbow;
  Vec2 wrist;
  double wristAngle = 0.0;
  std::array<Capsule, 2> links;
  std::array<Aabb2, 2> linkBoxes;
  Aabb2 box;
};

struct ObjectState {
  Polygon world;
  Aabb2 box;
};

/// The bodies of one state, by pointer into frame states or scratch states. `movingObjects` and
/// `movingArms` (null: everything) restrict the checks to what may have changed since the last
/// checked state.
struct StateView {
  std::vector<const ObjectState*> objects;
  std::vector<const ArmState*> arms;
  const std::vector<char>* movingObjects = nullptr;
  const std::vector<char>* movingArms = nullptr;
};

ArmState makeArmState(const Arm& arm, const ArmConfig& q);
ObjectState makeObjectState(const MovableObject& object, const Pose2& pose);
/// makeObjectState into an existing state, reusing its storage (one sine and cosine per pose).
void setObjectState(ObjectState& state, const MovableObject& object, const Pose2& pose);

}  // namespace mamp::sequencing::validation
