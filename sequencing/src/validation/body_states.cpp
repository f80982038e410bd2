#include "validation/body_states.h"

#include <cmath>

#include "mamp/core/arm_kinematics.h"

namespace mamp::sequencing::validation {

ArmState makeArmState(const Arm& arm, const ArmConfig& q) {
  const ArmPose pose = forwardKinematics(arm, q);
  ArmState s;
  s.elbow = pose.elbow;
  s.wrist = pose.wrist;
  s.wristAngle = pose.wristAngle;
  const double radius = 0.5 * arm.linkWidth;
  s.links = {Capsule{pose.base, pose.elbow, radius}, Capsule{pose.elbow, pose.wrist, radius}};
  s.linkBoxes = {s.links[0].bounds(), s.links[1].bounds()};
  s.box = s.linkBoxes[0];
  s.box.expand(s.linkBoxes[1]);
  return s;
}

ObjectState makeObjectState(const MovableObject& object, const Pose2& pose) {
  ObjectState s;
  setObjectState(s, object, pose);
  return s;
}

void setObjectState(ObjectState& state, const MovableObject& object, const Pose2& pose) {
  // transformed(), with the rotation computed once: the same arithmetic, the same bits.
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const auto& local = object.polygon.vertices;
  auto& world = state.world.vertices;
  world.resize(local.size());
  for (std::size_t i = 0; i < local.size(); ++i)
    world[i] = Vec2(pose.x + (c * local[i].x() - s * local[i].y()),
                    pose.y + (s * local[i].x() + c * local[i].y()));
  state.box = boundingBox(state.world);
}

}  // namespace mamp::sequencing::validation
