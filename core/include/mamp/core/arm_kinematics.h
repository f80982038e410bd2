// Planar 3R arm kinematics (binding convention, docs/scene-format.md):
//   elbow p1 = base + l1 (cos q1, sin q1); wrist p2 = p1 + l2 (cos(q1+q2), sin(q1+q2));
//   wrist angle phi = q1 + q2 + q3.
#pragma once

#include <array>
#include <optional>

#include "mamp/core/capsule.h"
#include "mamp/core/scene.h"

namespace mamp {

/// Which of the two inverse-kinematics solutions: the sign of q2.
enum class ElbowBranch : int { Positive = 0, Negative = 1 };

const char* toString(ElbowBranch branch);

struct ArmPose {
  Vec2 base;
  Vec2 elbow;
  Vec2 wrist;
  double wristAngle = 0.0;
};

ArmPose forwardKinematics(const Arm& arm, const ArmConfig& q);

/// The two links as capsules of the arm's link width.
std::array<Capsule, 2> linkCapsules(const Arm& arm, const ArmConfig& q);
/// The same from the arm's forward kinematics, already computed.
std::array<Capsule, 2> linkCapsules(const Arm& arm, const ArmPose& pose);

/// True when the wrist can be put on `point` (|l1 - l2| <= distance from base <= l1 + l2).
bool canReach(const Arm& arm, const Vec2& point);
/// True when `point` lies at least `margin` inside that annulus (the arm planning stage's rule).
bool reachesWithMargin(const Arm& arm, const Vec2& point, double margin);

/// Joint angles that put the wrist on `point` with wrist angle `wristAngle` on the given elbow
/// branch (angles wrapped to [-pi, pi)), or nothing when the point is out of reach.
std::optional<ArmConfig> inverseKinematics(const Arm& arm, const Vec2& point, double wristAngle,
                                           ElbowBranch branch);

/// The branch a configuration lies on (q2 = 0 and q2 = pi belong to both; Positive is reported).
ElbowBranch branchOf(const ArmConfig& q);

/// Upper bound on how far any point of the arm's links moves along the joint-space straight
/// line (shortest arcs) from `from` to `to`; the wrist joint q3 moves no link.
double maxLinkDisplacement(const Arm& arm, const ArmConfig& from, const ArmConfig& to);

/// Joint-space interpolation along shortest arcs, angles wrapped.
ArmConfig interpolate(const ArmConfig& from, const ArmConfig& to, double t);

}  // namespace mamp
