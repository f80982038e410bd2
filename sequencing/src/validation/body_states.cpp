#include "validation/body_states.h"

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
  s.world = transformed(object.polygon, pose);
  s.box = boundingBox(s.world);
  return s;
}

}  // namespace mamp::sequencing::validation
