#include "mamp/core/arm_kinematics.h"

#include <algorithm>
#include <cmath>

namespace mamp {

const char* toString(ElbowBranch branch) {
  return branch == ElbowBranch::Positive ? "positive" : "negative";
}

ArmPose forwardKinematics(const Arm& arm, const ArmConfig& q) {
  ArmPose pose;
  pose.base = arm.base;
  pose.elbow = arm.base + arm.link1 * Vec2(std::cos(q[0]), std::sin(q[0]));
  pose.wrist = pose.elbow + arm.link2 * Vec2(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]));
  pose.wristAngle = wrapAngle(q[0] + q[1] + q[2]);
  return pose;
}

std::array<Capsule, 2> linkCapsules(const Arm& arm, const ArmConfig& q) {
  return linkCapsules(arm, forwardKinematics(arm, q));
}

std::array<Capsule, 2> linkCapsules(const Arm& arm, const ArmPose& pose) {
  const double radius = 0.5 * arm.linkWidth;
  return {Capsule{pose.base, pose.elbow, radius}, Capsule{pose.elbow, pose.wrist, radius}};
}

namespace {
constexpr double kReachTolerance = 1e-9;
}

bool canReach(const Arm& arm, const Vec2& point) {
  const double d = (point - arm.base).norm();
  return d <= arm.link1 + arm.link2 + kReachTolerance &&
         d >= std::abs(arm.link1 - arm.link2) - kReachTolerance;
}

bool reachesWithMargin(const Arm& arm, const Vec2& point, double margin) {
  if (margin <= 0.0) return canReach(arm, point);
  const double d = (point - arm.base).norm();
  return d <= arm.link1 + arm.link2 - margin && d >= std::abs(arm.link1 - arm.link2) + margin;
}

std::optional<ArmConfig> inverseKinematics(const Arm& arm, const Vec2& point, double wristAngle,
                                           ElbowBranch branch) {
  if (!canReach(arm, point)) return std::nullopt;
  const Vec2 d = point - arm.base;
  const double l1 = arm.link1, l2 = arm.link2;
  const double cosQ2 =
      std::clamp((d.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  double q2 = std::acos(cosQ2);
  if (branch == ElbowBranch::Negative) q2 = -q2;
  const double q1 =
      std::atan2(d.y(), d.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  return ArmConfig{wrapAngle(q1), wrapAngle(q2), wrapAngle(wristAngle - q1 - q2)};
}

ElbowBranch branchOf(const ArmConfig& q) {
  return wrapAngle(q[1]) < 0.0 && wrapAngle(q[1]) > -kPi ? ElbowBranch::Negative
                                                         : ElbowBranch::Positive;
}

double maxLinkDisplacement(const Arm& arm, const ArmConfig& from, const ArmConfig& to) {
  const double dq1 = std::abs(angleDifference(from[0], to[0]));
  const double dq2 = std::abs(angleDifference(from[1], to[1]));
  // A point of link 2 at distance s from the elbow moves at most l1|dq1| + s(|dq1| + |dq2|).
  return (arm.link1 + arm.link2) * dq1 + arm.link2 * dq2;
}

ArmConfig interpolate(const ArmConfig& from, const ArmConfig& to, double t) {
  ArmConfig out;
  for (int j = 0; j < 3; ++j) out[j] = wrapAngle(from[j] + t * angleDifference(from[j], to[j]));
  return out;
}

}  // namespace mamp
