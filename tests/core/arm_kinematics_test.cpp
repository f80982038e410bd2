// Planar 3R arm kinematics against the binding convention of docs/scene-format.md:
//   elbow p1 = base + l1 (cos q1, sin q1); wrist p2 = p1 + l2 (cos(q1+q2), sin(q1+q2));
//   wrist angle phi = q1 + q2 + q3.
// Inverse kinematics is checked by round trips on random reachable points for both elbow
// branches, and maxLinkDisplacement against densely sampled motions of points on both links.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/exact_geometry.h"
#include "support/scene_builders.h"
#include "support/test_budget.h"

namespace mamp {
namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Arm makeArm(const Vec2& base, double l1, double l2, double width = 0.4) {
  return test::armAt("ARM", base, l1, l2, width);
}

Arm randomArm(std::mt19937& rng) {
  const double l1 = uniform(rng, 0.5, 9.0);
  // A quarter of the arms have equal links (no unreachable hole around the base).
  const double l2 = rng() % 4 == 0 ? l1 : uniform(rng, 0.5, 9.0);
  return makeArm({uniform(rng, -10, 10), uniform(rng, -10, 10)}, l1, l2);
}

ArmConfig randomConfig(std::mt19937& rng) {
  return {uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi)};
}

TEST(ArmKinematicsTest, ForwardKinematicsFollowsTheBindingConvention) {
  const Arm arm = makeArm({1.0, 2.0}, 3.0, 2.0);
  // q = (90, -90, 45) degrees: elbow straight up, forearm to the right, wrist at 45 degrees.
  const ArmPose pose = forwardKinematics(arm, {kPi / 2, -kPi / 2, kPi / 4});
  EXPECT_TRUE(pose.base.isApprox(Vec2(1, 2)));
  EXPECT_LT((pose.elbow - Vec2(1, 5)).norm(), 1e-15);
  EXPECT_LT((pose.wrist - Vec2(3, 5)).norm(), 1e-15);
  EXPECT_NEAR(pose.wristAngle, kPi / 4, 1e-15);

  std::mt19937 rng(1);
  for (int k = 0; k < 1000; ++k) {
    const Arm a = randomArm(rng);
    ArmConfig q = randomConfig(rng);
    q[0] += kTwoPi * static_cast<int>(rng() % 3) - kTwoPi;  // unwrapped input is fine too
    const ArmPose p = forwardKinematics(a, q);
    const Vec2 elbow = a.base + a.link1 * Vec2(std::cos(q[0]), std::sin(q[0]));
    const Vec2 wrist = elbow + a.link2 * Vec2(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]));
    EXPECT_LT((p.elbow - elbow).norm(), 1e-12);
    EXPECT_LT((p.wrist - wrist).norm(), 1e-12);
    EXPECT_NEAR(angleDifference(q[0] + q[1] + q[2], p.wristAngle), 0.0, 1e-12);
    EXPECT_GE(p.wristAngle, -kPi);
    EXPECT_LT(p.wristAngle, kPi);
    EXPECT_NEAR((p.elbow - p.base).norm(), a.link1, 1e-12);
    EXPECT_NEAR((p.wrist - p.elbow).norm(), a.link2, 1e-12);
  }
}

TEST(ArmKinematicsTest, WristJointMovesNoLink) {
  const Arm arm = makeArm({0, 0}, 2.0, 1.5);
  const ArmPose a = forwardKinematics(arm, {0.3, 0.7, -2.0});
  const ArmPose b = forwardKinematics(arm, {0.3, 0.7, 1.0});
  EXPECT_EQ(a.elbow, b.elbow);
  EXPECT_EQ(a.wrist, b.wrist);
  EXPECT_NEAR(angleDifference(a.wristAngle, b.wristAngle), 3.0, 1e-12);
}

TEST(ArmKinematicsTest, LinkCapsules) {
  const Arm arm = makeArm({1, 1}, 8.5, 8.5, 0.4);
  const ArmConfig q{0.4, -1.1, 0.2};
  const auto links = linkCapsules(arm, q);
  const ArmPose pose = forwardKinematics(arm, q);
  EXPECT_EQ(links[0].a, pose.base);
  EXPECT_EQ(links[0].b, pose.elbow);
  EXPECT_EQ(links[1].a, pose.elbow);
  EXPECT_EQ(links[1].b, pose.wrist);
  EXPECT_DOUBLE_EQ(links[0].radius, 0.2);
  EXPECT_DOUBLE_EQ(links[1].radius, 0.2);
}

TEST(ArmKinematicsTest, InverseKinematicsRoundTripOnBothBranches) {
  std::mt19937 rng(12345);
  constexpr int kPoints = 12000;
  int counts[2] = {0, 0};
  int folded = 0;
  for (int k = 0; k < kPoints; ++k) {
    const Arm arm = randomArm(rng);
    const double inner = std::abs(arm.link1 - arm.link2), outer = arm.link1 + arm.link2;
    // Radii spread over the annulus, some within 1e-9 of its rims.
    double r = uniform(rng, inner, outer);
    if (k % 50 == 0) r = outer - 1e-10;
    if (k % 50 == 1) r = inner + 1e-10;
    const Vec2 target = arm.base + r * rotate(Vec2::UnitX(), uniform(rng, -kPi, kPi));
    const double phi = uniform(rng, -3 * kPi, 3 * kPi);
    ASSERT_TRUE(canReach(arm, target));
    for (ElbowBranch branch : {ElbowBranch::Positive, ElbowBranch::Negative}) {
      const auto q = inverseKinematics(arm, target, phi, branch);
      ASSERT_TRUE(q.has_value()) << "r " << r << " in [" << inner << ", " << outer << "]";
      for (double angle : *q) {
        EXPECT_GE(angle, -kPi);
        EXPECT_LT(angle, kPi);
      }
      const ArmPose pose = forwardKinematics(arm, *q);
      ASSERT_LT((pose.wrist - target).norm(), 1e-9) << "branch " << toString(branch) << " r " << r;
      EXPECT_NEAR(angleDifference(phi, pose.wristAngle), 0.0, 1e-12);
      // Straight (q2 = 0) and folded (q2 = +-pi) arms lie on both branches; elsewhere the sign of
      // q2 is the branch asked for.
      if (std::abs(std::sin((*q)[1])) > 1e-12) {
        EXPECT_EQ(branchOf(*q), branch);
        EXPECT_EQ((*q)[1] < 0.0, branch == ElbowBranch::Negative);
      } else {
        ++folded;
      }
      ++counts[static_cast<int>(branch)];
    }
  }
  EXPECT_EQ(counts[0], kPoints);
  EXPECT_EQ(counts[1], kPoints);
  EXPECT_LT(folded, kPoints / 20);  // only some of the rim points
}

TEST(ArmKinematicsTest, TheTwoBranchesMirrorEachOtherAboutTheBaseWristLine) {
  const Arm arm = makeArm({0, 0}, 3.0, 2.0);
  const Vec2 target(3.0, 2.5);
  const auto up = inverseKinematics(arm, target, 0.0, ElbowBranch::Positive);
  const auto down = inverseKinematics(arm, target, 0.0, ElbowBranch::Negative);
  ASSERT_TRUE(up && down);
  EXPECT_NEAR((*up)[1], -(*down)[1], 1e-12);
  const Vec2 e1 = forwardKinematics(arm, *up).elbow, e2 = forwardKinematics(arm, *down).elbow;
  EXPECT_GT((e1 - e2).norm(), 0.1);
  // Mirror images: same distance from the base-target line, on opposite sides.
  EXPECT_NEAR(cross(target, e1), -cross(target, e2), 1e-12);
  // The positive branch bends counter-clockwise: the elbow is to the right of base -> wrist.
  EXPECT_LT(cross(target, e1), 0.0);
}

TEST(ArmKinematicsTest, UnreachablePointsHaveNoSolution) {
  std::mt19937 rng(8);
  for (int k = 0; k < 2000; ++k) {
    Arm arm = randomArm(rng);
    if (std::abs(arm.link1 - arm.link2) < 0.1) arm.link2 = arm.link1 + 0.5 + uniform(rng, 0.0, 2.0);
    const double inner = std::abs(arm.link1 - arm.link2), outer = arm.link1 + arm.link2;
    const Vec2 direction = rotate(Vec2::UnitX(), uniform(rng, -kPi, kPi));
    const Vec2 far = arm.base + (outer * (1.0 + uniform(rng, 1e-6, 1.0))) * direction;
    const Vec2 near = arm.base + (inner * uniform(rng, 0.0, 1.0 - 1e-6)) * direction;
    for (const Vec2& p : {far, near}) {
      EXPECT_FALSE(canReach(arm, p));
      EXPECT_FALSE(inverseKinematics(arm, p, 0.0, ElbowBranch::Positive).has_value());
      EXPECT_FALSE(inverseKinematics(arm, p, 0.0, ElbowBranch::Negative).has_value());
    }
  }
  // Equal links reach the base itself (folded back) but nothing beyond l1 + l2.
  const Arm equal = makeArm({2, 3}, 4.0, 4.0);
  const auto folded = inverseKinematics(equal, {2, 3}, 1.0, ElbowBranch::Positive);
  ASSERT_TRUE(folded.has_value());
  EXPECT_LT((forwardKinematics(equal, *folded).wrist - Vec2(2, 3)).norm(), 1e-12);
  EXPECT_FALSE(inverseKinematics(equal, {2, 3 + 8.001}, 0.0, ElbowBranch::Positive).has_value());
}

TEST(ArmKinematicsTest, CanReachIsTheAnnulus) {
  const Arm arm = makeArm({1, 1}, 5.0, 3.0);  // reaches 2 <= d <= 8
  EXPECT_TRUE(canReach(arm, {9, 1}));
  EXPECT_TRUE(canReach(arm, {3, 1}));
  EXPECT_TRUE(canReach(arm, {1, 6}));
  EXPECT_FALSE(canReach(arm, {9.001, 1}));
  EXPECT_FALSE(canReach(arm, {2.999, 1}));
  EXPECT_FALSE(canReach(arm, {1, 1}));
  std::mt19937 rng(31);
  for (int k = 0; k < 5000; ++k) {
    const Vec2 p(uniform(rng, -9, 11), uniform(rng, -9, 11));
    const double d = (p - arm.base).norm();
    if (std::abs(d - 2.0) < 1e-6 || std::abs(d - 8.0) < 1e-6) continue;
    EXPECT_EQ(canReach(arm, p), d >= 2.0 && d <= 8.0) << p.transpose();
  }
}

TEST(ArmKinematicsTest, BranchOfAndNames) {
  EXPECT_EQ(branchOf({0, 0.5, 0}), ElbowBranch::Positive);
  EXPECT_EQ(branchOf({0, -0.5, 0}), ElbowBranch::Negative);
  EXPECT_EQ(branchOf({0, 0.0, 0}), ElbowBranch::Positive);  // straight: both, Positive reported
  EXPECT_EQ(branchOf({0, kPi, 0}), ElbowBranch::Positive);  // folded: both, Positive reported
  EXPECT_EQ(branchOf({0, -kPi, 0}), ElbowBranch::Positive);
  EXPECT_EQ(branchOf({0, kTwoPi - 0.5, 0}), ElbowBranch::Negative);  // wraps to -0.5
  EXPECT_EQ(branchOf({0, -kTwoPi + 0.5, 0}), ElbowBranch::Positive);
  EXPECT_STREQ(toString(ElbowBranch::Positive), "positive");
  EXPECT_STREQ(toString(ElbowBranch::Negative), "negative");
}

TEST(ArmKinematicsTest, InterpolateTakesShortestArcs) {
  const ArmConfig from{3.0, -0.5, 0.0}, to{-3.0, 0.5, 2.0};
  const ArmConfig start = interpolate(from, to, 0.0), end = interpolate(from, to, 1.0);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(angleDifference(from[j], start[j]), 0.0, 1e-15);
    EXPECT_NEAR(angleDifference(to[j], end[j]), 0.0, 1e-15);
  }
  const ArmConfig mid = interpolate(from, to, 0.5);
  EXPECT_NEAR(std::abs(mid[0]), kPi, 1e-12);  // 3 -> -3 crosses pi, not 0
  EXPECT_NEAR(mid[1], 0.0, 1e-15);
  EXPECT_NEAR(mid[2], 1.0, 1e-15);
}

/// Position of the point at arc length s along the arm (link 1 for s <= l1, then link 2).
Vec2 armPoint(const Arm& arm, const ArmConfig& q, double s) {
  const ArmPose pose = forwardKinematics(arm, q);
  if (s <= arm.link1) return pose.base + (s / arm.link1) * (pose.elbow - pose.base);
  return pose.elbow + ((s - arm.link1) / arm.link2) * (pose.wrist - pose.elbow);
}

TEST(ArmKinematicsTest, MaxLinkDisplacementBoundsEveryLinkPoint) {
  std::mt19937 rng(777);
  const int kPairs = test::budgeted(2000);
  constexpr int kSteps = 48, kPointsPerLink = 12;
  double tightest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kPairs; ++k) {
    const Arm arm = randomArm(rng);
    const ArmConfig from = randomConfig(rng);
    ArmConfig to = randomConfig(rng);
    if (k % 3 == 0) {  // small motions as well as large ones
      for (int j = 0; j < 3; ++j) to[j] = from[j] + uniform(rng, -0.05, 0.05);
    }
    const double bound = maxLinkDisplacement(arm, from, to);
    ASSERT_GE(bound, 0.0);
    double largest = 0.0;
    for (int step = 1; step <= kSteps; ++step) {
      const ArmConfig q = interpolate(from, to, static_cast<double>(step) / kSteps);
      for (int m = 0; m <= 2 * kPointsPerLink; ++m) {
        const double s = (arm.link1 + arm.link2) * m / (2.0 * kPointsPerLink);
        const double moved = (armPoint(arm, q, s) - armPoint(arm, from, s)).norm();
        largest = std::max(largest, moved);
        ASSERT_LE(moved, bound + 1e-9) << "pair " << k << " step " << step << " s " << s;
      }
    }
    if (largest > 1e-6) tightest = std::min(tightest, bound / largest);
  }
  EXPECT_GE(tightest, 1.0 - 1e-9);
  // The bound is symmetric and ignores the wrist joint.
  const Arm arm = makeArm({0, 0}, 3, 2);
  EXPECT_DOUBLE_EQ(maxLinkDisplacement(arm, {0.1, 0.2, 0.3}, {0.5, -0.4, 2.0}),
                   maxLinkDisplacement(arm, {0.5, -0.4, 2.0}, {0.1, 0.2, 0.3}));
  EXPECT_DOUBLE_EQ(maxLinkDisplacement(arm, {0.1, 0.2, 0.3}, {0.1, 0.2, -2.5}), 0.0);
}

TEST(ArmKinematicsTest, MaxLinkDisplacementIsTightForAStraightArmTurningAtTheBase) {
  // A straight arm turning by a small angle at the base: the wrist moves almost (l1 + l2) dq.
  const Arm arm = makeArm({0, 0}, 3, 2);
  const double dq = 1e-3;
  const double bound = maxLinkDisplacement(arm, {0, 0, 0}, {dq, 0, 0});
  const double wristMoved =
      (forwardKinematics(arm, {dq, 0, 0}).wrist - forwardKinematics(arm, {0, 0, 0}).wrist).norm();
  EXPECT_LE(wristMoved, bound);
  EXPECT_GT(wristMoved, 0.999 * bound);
  // Across the +-pi seam the motion is short, and so is the bound.
  EXPECT_NEAR(maxLinkDisplacement(arm, {kPi - 0.01, 0, 0}, {-kPi + 0.01, 0, 0}), 5 * 0.02, 1e-12);
}

}  // namespace
}  // namespace mamp
