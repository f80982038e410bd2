// Grasps: enumeration of candidate grasps, the arm configurations that hold a grasp point and
// the inverse (the pose of a held object), arm-arm collision rejection, and graspability of
// koga1992's feeders and goals as the scene file describes them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/grasping.h"
#include "mamp/core/scene_loader.h"
#include "support/scene_builders.h"

namespace mamp {
namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Scene koga() {
  return test::kogaScene();
}

/// This file's arms: links 0.4 wide.
Arm makeArm(const std::string& name, const Vec2& base, double l1, double l2,
            const ArmConfig& rest) {
  return test::armAt(name, base, l1, l2, 0.4, rest);
}

/// Three arms around a 12 x 8 table; object 0 is a bar needing one arm, object 1 the same bar
/// needing two, each with three grasp points.
Scene threeArmScene() {
  Scene scene;
  scene.name = "three_arms";
  scene.workspace = {{0, 0}, {12, 8}};
  scene.arms = {makeArm("A", {0, 0}, 3.5, 3.5, {kPi / 2, kPi - 0.2, 0}),
                makeArm("B", {12, 0}, 3.5, 3.5, {kPi / 2, -(kPi - 0.2), 0}),
                makeArm("C", {6, 8}, 3.5, 3.5, {0, kPi - 0.2, 0})};
  MovableObject bar;
  bar.polygon = {{{-1.5, -0.3}, {1.5, -0.3}, {1.5, 0.3}, {-1.5, 0.3}}};
  bar.grasps = {{-1.2, 0}, {0, 0}, {1.2, 0}};
  bar.initial = {6, 4, 0};
  bar.name = "BAR_1";
  bar.armsRequired = 1;
  scene.objects.push_back(bar);
  bar.name = "BAR_2";
  bar.armsRequired = 2;
  scene.objects.push_back(bar);
  return scene;
}

using HoldKey = std::tuple<int, int, int>;
HoldKey key(const ArmHold& h) {
  return {h.arm, h.graspPoint, static_cast<int>(h.branch)};
}

TEST(GraspingTest, OneArmCandidatesAreEveryArmPointAndBranch) {
  for (const Scene& scene : {koga(), threeArmScene()}) {
    for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
      const MovableObject& object = scene.objects[o];
      if (object.armsRequired != 1) continue;
      const auto grasps = candidateGrasps(scene, o);
      ASSERT_EQ(grasps.size(), scene.arms.size() * object.grasps.size() * 2) << object.name;
      std::set<HoldKey> seen;
      for (std::size_t k = 0; k < grasps.size(); ++k) {
        ASSERT_EQ(grasps[k].holds.size(), 1u);
        const ArmHold& h = grasps[k].holds[0];
        EXPECT_GE(h.arm, 0);
        EXPECT_LT(h.arm, static_cast<int>(scene.arms.size()));
        EXPECT_GE(h.graspPoint, 0);
        EXPECT_LT(h.graspPoint, static_cast<int>(object.grasps.size()));
        EXPECT_TRUE(seen.insert(key(h)).second) << "duplicate " << describe(scene, grasps[k]);
        // Fixed order: arms, then grasp points, then branches.
        if (k > 0) {
          EXPECT_LT(key(grasps[k - 1].holds[0]), key(h));
        }
      }
    }
  }
}

TEST(GraspingTest, TwoArmCandidatesUseDistinctArmsAndPointsInBothAssignments) {
  const Scene kogaScene = koga();
  const Scene three = threeArmScene();
  struct Case {
    const Scene* scene;
    int object;
  };
  for (const Case& c : {Case{&kogaScene, kogaScene.objectIndex("OBJ_2")}, Case{&three, 1}}) {
    const Scene& scene = *c.scene;
    const MovableObject& object = scene.objects[c.object];
    ASSERT_EQ(object.armsRequired, 2);
    const std::size_t arms = scene.arms.size(), points = object.grasps.size();
    const auto grasps = candidateGrasps(scene, c.object);
    // Unordered pairs of arms (listed in increasing index) x ordered pairs of distinct points x
    // two branches per arm.
    EXPECT_EQ(grasps.size(), arms * (arms - 1) / 2 * points * (points - 1) * 4) << object.name;
    std::set<std::vector<HoldKey>> seen;
    std::set<std::tuple<int, int, int, int>> assignments;  // (arm1, point1, arm2, point2)
    for (const Grasp& g : grasps) {
      ASSERT_EQ(g.holds.size(), 2u);
      const ArmHold &h1 = g.holds[0], &h2 = g.holds[1];
      EXPECT_LT(h1.arm, h2.arm) << describe(scene, g);
      EXPECT_NE(h1.graspPoint, h2.graspPoint) << describe(scene, g);
      EXPECT_TRUE(seen.insert({key(h1), key(h2)}).second) << "duplicate " << describe(scene, g);
      assignments.insert({h1.arm, h1.graspPoint, h2.arm, h2.graspPoint});
      EXPECT_TRUE(g.usesArm(h1.arm));
      EXPECT_TRUE(g.usesArm(h2.arm));
    }
    // For every pair of arms and of points, both assignments of the points to the arms appear.
    for (int a1 = 0; a1 < static_cast<int>(arms); ++a1)
      for (int a2 = a1 + 1; a2 < static_cast<int>(arms); ++a2)
        for (int p = 0; p < static_cast<int>(points); ++p)
          for (int q = 0; q < static_cast<int>(points); ++q)
            if (p != q) {
              EXPECT_EQ(assignments.count({a1, p, a2, q}), 1u) << a1 << a2 << p << q;
            }
  }
  // koga1992's OBJ_2: ARM_1@g0 + ARM_2@g1 and ARM_1@g1 + ARM_2@g0, four branch choices each.
  EXPECT_EQ(candidateGrasps(kogaScene, kogaScene.objectIndex("OBJ_2")).size(), 8u);
}

TEST(GraspingTest, DescribeAndUsesArm) {
  const Scene scene = koga();
  const Grasp grasp{{{0, 0, ElbowBranch::Positive}, {1, 1, ElbowBranch::Negative}}};
  EXPECT_EQ(describe(scene, grasp), "ARM_1@g0/positive + ARM_2@g1/negative");
  const Grasp single{{{1, 0, ElbowBranch::Negative}}};
  EXPECT_EQ(describe(scene, single), "ARM_2@g0/negative");
  EXPECT_TRUE(single.usesArm(1));
  EXPECT_FALSE(single.usesArm(0));
  EXPECT_NE(grasp, single);
  EXPECT_EQ(single, (Grasp{{{1, 0, ElbowBranch::Negative}}}));
}

TEST(GraspingTest, HoldConfigurationPutsTheWristOnTheGraspPoint) {
  const Scene scene = threeArmScene();
  std::mt19937 rng(606);
  int held = 0, unreachable = 0;
  for (int k = 0; k < 3000; ++k) {
    const Pose2 pose{uniform(rng, -2, 14), uniform(rng, -2, 10), uniform(rng, -kPi, kPi)};
    const ArmHold hold{static_cast<int>(rng() % 3), static_cast<int>(rng() % 3),
                       rng() % 2 ? ElbowBranch::Positive : ElbowBranch::Negative};
    const Arm& arm = scene.arms[hold.arm];
    const Vec2 point = transformPoint(pose, scene.objects[0].grasps[hold.graspPoint]);
    const auto q = holdConfiguration(scene, 0, pose, hold);
    ASSERT_EQ(q.has_value(), canReach(arm, point));
    if (!q) {
      ++unreachable;
      continue;
    }
    ++held;
    const ArmPose fk = forwardKinematics(arm, *q);
    EXPECT_LT((fk.wrist - point).norm(), 1e-9);
    EXPECT_NEAR(angleDifference(pose.theta, fk.wristAngle), 0.0, 1e-12);  // zero grip offset
    EXPECT_EQ(branchOf(*q), hold.branch);
    // heldObjectPose inverts it.
    const Pose2 back = heldObjectPose(arm, *q, scene.objects[0].grasps[hold.graspPoint]);
    EXPECT_NEAR(back.x, pose.x, 1e-9);
    EXPECT_NEAR(back.y, pose.y, 1e-9);
    EXPECT_NEAR(angleDifference(pose.theta, back.theta), 0.0, 1e-12);
  }
  EXPECT_GT(held, 1000);
  EXPECT_GT(unreachable, 100);
}

TEST(GraspingTest, HeldObjectPoseFollowsTheWrist) {
  const Scene scene = threeArmScene();
  const Arm& arm = scene.arms[0];
  std::mt19937 rng(5);
  for (int k = 0; k < 1000; ++k) {
    const ArmConfig q{uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi)};
    const int g = static_cast<int>(rng() % 3);
    const Vec2 grasp = scene.objects[0].grasps[g];
    const Pose2 pose = heldObjectPose(arm, q, grasp);
    const ArmPose fk = forwardKinematics(arm, q);
    // The grasp point of the object at that pose is on the wrist, the object turned with it.
    EXPECT_LT((transformPoint(pose, grasp) - fk.wrist).norm(), 1e-12);
    EXPECT_NEAR(angleDifference(fk.wristAngle, pose.theta), 0.0, 1e-12);
    // And the hold of that pose on q's branch gives q back.
    const auto again = holdConfiguration(scene, 0, pose, {0, g, branchOf(q)});
    ASSERT_TRUE(again.has_value());
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(angleDifference(q[j], (*again)[j]), 0.0, 1e-7) << j;
  }
}

/// True when any link of arm a at qa meets any link of arm b at qb, by the exact capsule distance.
bool linksMeet(const Arm& a, const ArmConfig& qa, const Arm& b, const ArmConfig& qb) {
  for (const auto& la : linkCapsules(a, qa))
    for (const auto& lb : linkCapsules(b, qb))
      if (exact::capsuleDistance(la, lb) <= 0.0) return true;
  return false;
}

TEST(GraspingTest, GraspConfigurationRejectsAnArmInTheWay) {
  const Scene scene = koga();
  const SceneGeometry geometry(scene, 0.0);  // exact: the reference has no clearance
  const int obj1 = scene.objectIndex("OBJ_1");
  const Pose2 pose = scene.objects[obj1].initial;
  const Grasp grasp{{{0, 0, ElbowBranch::Positive}}};
  const auto rest = geometry.restConfigs();
  const auto free = graspConfiguration(geometry, obj1, pose, grasp, rest);
  ASSERT_TRUE(free.has_value());
  ASSERT_EQ(free->size(), 1u);
  // Put ARM_2's wrist on ARM_1's forearm, 1.5 short of ARM_1's wrist, as it holds the object.
  const ArmPose holding = forwardKinematics(scene.arms[0], (*free)[0]);
  const Vec2 onForearm = holding.wrist + 1.5 * (holding.elbow - holding.wrist).normalized();
  const auto blocking = inverseKinematics(scene.arms[1], onForearm, 0.0, ElbowBranch::Positive);
  ASSERT_TRUE(blocking.has_value());
  ASSERT_TRUE(linksMeet(scene.arms[0], (*free)[0], scene.arms[1], *blocking));
  std::vector<ArmConfig> arms = rest;
  arms[1] = *blocking;
  EXPECT_FALSE(graspConfiguration(geometry, obj1, pose, grasp, arms).has_value());
  // ARM_2 can still take the object itself: as the holder, its given configuration is replaced.
  const auto byArm2 =
      graspConfiguration(geometry, obj1, pose, {{{1, 0, ElbowBranch::Positive}}}, arms);
  ASSERT_TRUE(byArm2.has_value());
  EXPECT_LT((forwardKinematics(scene.arms[1], (*byArm2)[0]).wrist - pose.position()).norm(), 1e-9);
}

TEST(GraspingTest, GraspConfigurationMatchesAnExactReference) {
  // Random placements of both bars in the three-arm scene, the non-holding arm at random
  // configurations: a grasp is realisable exactly when every holder reaches its point and no two
  // arms' links meet (exact capsule distances), and the configurations are the IK solutions.
  const Scene scene = threeArmScene();
  const SceneGeometry geometry(scene, 0.0);  // exact: the reference has no clearance
  std::mt19937 rng(4711);
  int accepted = 0, rejectedForReach = 0, rejectedForCollision = 0;
  for (int k = 0; k < 400; ++k) {
    const Pose2 pose{uniform(rng, 2, 10), uniform(rng, 1.5, 6.5), uniform(rng, -kPi, kPi)};
    std::vector<ArmConfig> arms;
    for (int a = 0; a < 3; ++a)
      arms.push_back({uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi), 0.0});
    for (int object = 0; object < 2; ++object) {
      for (const Grasp& grasp : candidateGrasps(scene, object)) {
        bool reach = true;
        std::vector<ArmConfig> expected;
        std::vector<ArmConfig> placed = arms;
        for (const ArmHold& h : grasp.holds) {
          const auto q = inverseKinematics(
              scene.arms[h.arm], transformPoint(pose, scene.objects[object].grasps[h.graspPoint]),
              pose.theta, h.branch);
          if (!q) {
            reach = false;
            break;
          }
          expected.push_back(*q);
          placed[h.arm] = *q;
        }
        bool collide = false;
        if (reach)
          for (const ArmHold& h : grasp.holds)
            for (int other = 0; other < 3; ++other)
              if (other != h.arm &&
                  linksMeet(scene.arms[h.arm], placed[h.arm], scene.arms[other], placed[other]))
                collide = true;
        const auto result = graspConfiguration(geometry, object, pose, grasp, arms);
        ASSERT_EQ(result.has_value(), reach && !collide)
            << describe(scene, grasp) << " sample " << k;
        if (!reach)
          ++rejectedForReach;
        else if (collide)
          ++rejectedForCollision;
        else {
          ++accepted;
          ASSERT_EQ(result->size(), grasp.holds.size());
          for (std::size_t i = 0; i < expected.size(); ++i)
            for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ((*result)[i][j], expected[i][j]);
        }
      }
    }
    // Graspable exactly when some candidate is realisable.
    for (int object = 0; object < 2; ++object) {
      bool any = false;
      for (const Grasp& grasp : candidateGrasps(scene, object))
        any = any || graspConfiguration(geometry, object, pose, grasp, arms).has_value();
      EXPECT_EQ(isGraspable(geometry, object, pose, arms), any);
    }
  }
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(rejectedForReach, 1000);
  EXPECT_GT(rejectedForCollision, 1000);
}

TEST(GraspingTest, TwoHoldersCrossingEachOtherAreRejected) {
  // Arms at (0, 0) and (6, 0) holding a bar at (3, 3) by points 1 apart either side of its middle:
  // holding the far point makes the forearms cross.
  Scene scene;
  scene.name = "crossing";
  scene.workspace = {{-1, -1}, {7, 7}};
  scene.arms = {makeArm("L", {0, 0}, 3, 3, {kPi / 2, kPi - 0.2, 0}),
                makeArm("R", {6, 0}, 3, 3, {kPi / 2, -(kPi - 0.2), 0})};
  MovableObject bar;
  bar.name = "BAR";
  bar.polygon = {{{-1.5, -0.3}, {1.5, -0.3}, {1.5, 0.3}, {-1.5, 0.3}}};
  bar.grasps = {{-1, 0}, {1, 0}};
  bar.armsRequired = 2;
  bar.initial = {3, 3, 0};
  scene.objects.push_back(bar);
  const SceneGeometry geometry(scene, 0.0);  // exact: the reference has no clearance
  int uncrossed = 0, crossed = 0;
  for (const Grasp& grasp : candidateGrasps(scene, 0)) {
    const auto q = graspConfiguration(geometry, 0, bar.initial, grasp, geometry.restConfigs());
    const bool straight = grasp.holds[0].graspPoint == 0;  // L holds the left point
    if (straight) {
      uncrossed += q.has_value();
    } else {
      EXPECT_FALSE(q.has_value()) << describe(scene, grasp);
      crossed += q.has_value();
    }
  }
  EXPECT_GE(uncrossed, 1);
  EXPECT_EQ(crossed, 0);
  EXPECT_TRUE(isGraspable(geometry, 0, bar.initial, geometry.restConfigs()));
}

TEST(GraspingTest, Koga1992FeedersAndGoalsAreGraspableByTheArmsTheSceneNames) {
  const Scene scene = koga();
  const SceneGeometry geometry(scene, 0.0);  // exact: the reference has no clearance
  const auto rest = geometry.restConfigs();
  const int arm1 = scene.armIndex("ARM_1"), arm2 = scene.armIndex("ARM_2");
  auto realisable = [&](int object, const Pose2& pose) {
    std::vector<Grasp> out;
    for (const Grasp& g : candidateGrasps(scene, object))
      if (graspConfiguration(geometry, object, pose, g, rest)) out.push_back(g);
    return out;
  };
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    EXPECT_TRUE(isGraspable(geometry, o, scene.objects[o].initial, rest)) << scene.objects[o].name;
    ASSERT_TRUE(scene.objects[o].goal.has_value());
    EXPECT_TRUE(isGraspable(geometry, o, *scene.objects[o].goal, rest)) << scene.objects[o].name;
  }
  // OBJ_3: its feeder is out of ARM_2's reach and its goal out of ARM_1's (a handover).
  const int obj3 = scene.objectIndex("OBJ_3");
  for (const Grasp& g : realisable(obj3, scene.objects[obj3].initial))
    EXPECT_EQ(g.holds[0].arm, arm1);
  for (const Grasp& g : realisable(obj3, *scene.objects[obj3].goal))
    EXPECT_EQ(g.holds[0].arm, arm2);
  // OBJ_2: ARM_2 cannot reach the left grasp (g0) at the feeder, ARM_1 cannot reach it at the
  // goal, so the arms swap grasp points between the two.
  const int obj2 = scene.objectIndex("OBJ_2");
  const auto atFeeder = realisable(obj2, scene.objects[obj2].initial);
  const auto atGoal = realisable(obj2, *scene.objects[obj2].goal);
  ASSERT_FALSE(atFeeder.empty());
  ASSERT_FALSE(atGoal.empty());
  for (const Grasp& g : atFeeder)
    for (const ArmHold& h : g.holds)
      EXPECT_EQ(h.graspPoint, h.arm == arm1 ? 0 : 1) << describe(scene, g);
  for (const Grasp& g : atGoal)
    for (const ArmHold& h : g.holds)
      EXPECT_EQ(h.graspPoint, h.arm == arm1 ? 1 : 0) << describe(scene, g);
  // Far outside every arm's reach nothing is graspable.
  EXPECT_FALSE(isGraspable(geometry, obj3, {60, 60, 0}, rest));
  EXPECT_FALSE(
      holdConfiguration(scene, obj3, {60, 60, 0}, {arm1, 0, ElbowBranch::Positive}).has_value());
}

}  // namespace
}  // namespace mamp
