// The preliminary checks of the paper (section 2): koga1992 passes all of them, and each kind of
// impossible input fails the right check of the right subject, with a detail naming the cause.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_loader.h"
#include "support/scene_builders.h"

namespace mamp {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

Scene koga() {
  return test::kogaScene();
}

CheckReport check(Scene scene) {
  return runPreliminaryChecks(SceneGeometry(std::move(scene), 0.0));
}

/// The result for (subject, check), which must be present exactly once.
CheckResult find(const CheckReport& report, const std::string& subject, const std::string& name) {
  CheckResult found;
  int count = 0;
  for (const auto& r : report.results)
    if (r.subject == subject && r.check == name) {
      found = r;
      ++count;
    }
  EXPECT_EQ(count, 1) << subject << ": " << name;
  return found;
}

bool hasResult(const CheckReport& report, const std::string& subject, const std::string& name) {
  return std::any_of(report.results.begin(), report.results.end(),
                     [&](const CheckResult& r) { return r.subject == subject && r.check == name; });
}

std::vector<std::string> failedSubjects(const CheckReport& report) {
  std::vector<std::string> out;
  for (const auto& f : report.failures()) out.push_back(f.subject + ": " + f.check);
  return out;
}

TEST(PreliminaryChecksTest, Koga1992PassesEverything) {
  const CheckReport report = check(koga());
  EXPECT_TRUE(report.passed());
  EXPECT_TRUE(report.failures().empty()) << ::testing::PrintToString(failedSubjects(report));
  // One rest check, then per object and placement: inside, collision-free, graspable.
  EXPECT_EQ(report.results.size(), 1u + 3u * 2u * 3u);
  EXPECT_TRUE(find(report, "arms", "rest configurations collision-free").passed);
  for (const std::string object : {"OBJ_1", "OBJ_2", "OBJ_3"})
    for (const std::string placement : {"initial", "goal"})
      for (const std::string what : {" inside workspace", " collision-free", " graspable"}) {
        const CheckResult r = find(report, object, placement + what);
        EXPECT_TRUE(r.passed) << object << " " << placement << what << ": " << r.detail;
        EXPECT_TRUE(r.detail.empty());
      }
}

TEST(PreliminaryChecksTest, GoalOverlappingAnObstacle) {
  Scene scene = koga();
  scene.objects[scene.objectIndex("OBJ_1")].goal = Pose2{12.0, 10.0, 0.3};  // on corridor_floor
  const CheckReport report = check(scene);
  EXPECT_FALSE(report.passed());
  const CheckResult r = find(report, "OBJ_1", "goal collision-free");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("obstacle 'corridor_floor'"));
  EXPECT_TRUE(find(report, "OBJ_1", "goal inside workspace").passed);
  EXPECT_TRUE(find(report, "OBJ_1", "initial collision-free").passed);
  ASSERT_EQ(report.failures().size(), 1u) << ::testing::PrintToString(failedSubjects(report));
}

TEST(PreliminaryChecksTest, InitialPlacementOverlappingAnObstacle) {
  Scene scene = koga();
  scene.objects[scene.objectIndex("OBJ_3")].initial = Pose2{11.0, 3.0, 0.0};  // inside block_a
  const CheckReport report = check(scene);
  const CheckResult r = find(report, "OBJ_3", "initial collision-free");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("obstacle 'block_a'"));
}

TEST(PreliminaryChecksTest, GoalOverlappingAnotherObjectsGoal) {
  Scene scene = koga();
  // OBJ_1 half a unit from OBJ_3's goal (18.5, 12.25): the 1.5 and 1.6 wide squares overlap.
  scene.objects[scene.objectIndex("OBJ_1")].goal = Pose2{17.6, 12.25, 0.0};
  const CheckReport report = check(scene);
  const CheckResult one = find(report, "OBJ_1", "goal collision-free");
  EXPECT_FALSE(one.passed);
  EXPECT_THAT(one.detail, HasSubstr("object 'OBJ_3' at its goal"));
  const CheckResult three = find(report, "OBJ_3", "goal collision-free");
  EXPECT_FALSE(three.passed);
  EXPECT_THAT(three.detail, HasSubstr("object 'OBJ_1' at its goal"));
  // Initial placements are not compared with goals.
  EXPECT_TRUE(find(report, "OBJ_1", "initial collision-free").passed);
}

TEST(PreliminaryChecksTest, GoalPartlyOutsideTheWorkspace) {
  Scene scene = koga();
  scene.objects[scene.objectIndex("OBJ_2")].goal = Pose2{19.0, 12.25, 0.0};  // 2.5 half-length
  const CheckReport report = check(scene);
  const CheckResult r = find(report, "OBJ_2", "goal inside workspace");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("outside the workspace"));
}

/// This file's arms: links 0.3 wide.
Arm makeArm(const std::string& name, const Vec2& base, double l1, double l2,
            const ArmConfig& rest) {
  return test::armAt(name, base, l1, l2, 0.3, rest);
}

/// A 20 x 14 workspace with arms reaching 1..5 from (3, 3) and (17, 11), folded at rest, a box
/// (one arm) and a bar (two arms) whose grasp points lie 4.5 from each base, on the line between
/// them. Everything passes.
Scene reachScene() {
  Scene scene;
  scene.name = "reach";
  scene.workspace = {{0, 0}, {20, 14}};
  scene.arms = {makeArm("LEFT", {3, 3}, 3.0, 2.0, {0.0, kPi - 0.2, 0.0}),
                makeArm("RIGHT", {17, 11}, 3.0, 2.0, {kPi, kPi - 0.2, 0.0})};
  MovableObject box;
  box.name = "box";
  box.polygon = {{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}};
  box.grasps = {{0, 0}};
  box.initial = {6, 4, 0};
  box.goal = Pose2{15, 9, 0};
  const Vec2 dir = (scene.arms[1].base - scene.arms[0].base).normalized();
  const Vec2 left = scene.arms[0].base + 4.5 * dir, right = scene.arms[1].base - 4.5 * dir;
  const double half = 0.5 * (right - left).norm();
  const Vec2 middle = 0.5 * (left + right);
  MovableObject bar;
  bar.name = "bar";
  bar.polygon = {
      {{-half - 0.2, -0.25}, {half + 0.2, -0.25}, {half + 0.2, 0.25}, {-half - 0.2, 0.25}}};
  bar.grasps = {{-half, 0}, {half, 0}};
  bar.armsRequired = 2;
  bar.initial = {middle.x(), middle.y(), std::atan2(dir.y(), dir.x())};
  bar.goal = bar.initial;
  scene.objects = {box, bar};
  return scene;
}

TEST(PreliminaryChecksTest, ConstructedScenePasses) {
  const CheckReport report = check(reachScene());
  EXPECT_TRUE(report.passed()) << ::testing::PrintToString(failedSubjects(report));
}

TEST(PreliminaryChecksTest, UnreachableGoal) {
  Scene scene = reachScene();
  scene.objects[0].goal = Pose2{10, 1, 0};  // 7 from LEFT, farther from RIGHT
  const CheckReport report = check(scene);
  const CheckResult r = find(report, "box", "goal graspable");
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.detail, "no arm reaches any of its grasp points");
  EXPECT_TRUE(find(report, "box", "initial graspable").passed);
  ASSERT_EQ(report.failures().size(), 1u) << ::testing::PrintToString(failedSubjects(report));
}

TEST(PreliminaryChecksTest, GoalTooCloseToTheOnlyArmThatCouldReachIt) {
  Scene scene = reachScene();
  scene.objects[0].goal = Pose2{3.5, 3.4, 0};  // 0.64 from LEFT's base: inside its 1-wide hole
  const CheckReport report = check(scene);
  const CheckResult r = find(report, "box", "goal graspable");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("no arm reaches"));
}

// Grasp points just inside the bare reach but within the arm planning stage's margin fail, and
// the reason says it is the margin, not another arm.
TEST(PreliminaryChecksTest, GoalWithinTheReachMarginIsNamedAsSuch) {
  Scene scene = reachScene();
  const Vec2 base = scene.arms[0].base;
  scene.objects[0].goal = Pose2{base.x() + 4.98, base.y(), 0};  // reach 5, margin 0.05
  const CheckReport bare = runPreliminaryChecks(SceneGeometry(scene, 0.0), 0.0);
  EXPECT_TRUE(find(bare, "box", "goal graspable").passed);
  const CheckReport report = runPreliminaryChecks(SceneGeometry(scene, 0.0), 0.05);
  const CheckResult r = find(report, "box", "goal graspable");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("no arm reaches any of its grasp points"));
  EXPECT_THAT(r.detail, HasSubstr("inside the reach"));
  EXPECT_THAT(r.detail, Not(HasSubstr("collides")));
}

TEST(PreliminaryChecksTest, TwoArmObjectReachableByOnlyOneArm) {
  Scene scene = reachScene();
  auto& bar = scene.objects[1];
  bar.goal = Pose2{4.0, 7.0, 0.0};  // both ends within LEFT's reach, far from RIGHT
  const CheckReport report = check(scene);
  const CheckResult r = find(report, "bar", "goal graspable");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("no two distinct arms reach"));
  EXPECT_THAT(r.detail, HasSubstr("only LEFT reaches any"));
  EXPECT_TRUE(find(report, "bar", "initial graspable").passed);
  // Out of everyone's reach.
  bar.goal = Pose2{10.0, 7.0, kPi / 2};  // upright between the arms: each end 7 from a base
  const CheckResult none = find(check(scene), "bar", "goal graspable");
  EXPECT_FALSE(none.passed);
  EXPECT_THAT(none.detail, HasSubstr("no two distinct arms reach"));
  EXPECT_THAT(none.detail, HasSubstr("no arm reaches any"));
}

TEST(PreliminaryChecksTest, OneArmObjectReachableOnlyThroughAnotherArm) {
  // LEFT (links 3, 3 at the origin) can hold the box at (-3, 3) only with its elbow at (0, 3) or
  // at (-3, 0). RIGHT rests stretched along the line through both elbows, and cannot reach the
  // box itself (it reaches 6.5..8.5 from (2, 5); the box is 5.4 away).
  Scene scene;
  scene.name = "blocked";
  scene.workspace = {{-6, -7}, {6, 7}};
  scene.arms = {makeArm("LEFT", {0, 0}, 3.0, 3.0, {-kPi / 2, 0.0, 0.0}),
                makeArm("RIGHT", {2, 5}, 7.5, 1.0, {-3 * kPi / 4, 0.0, 0.0})};
  MovableObject box;
  box.name = "box";
  box.polygon = {{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}};
  box.grasps = {{0, 0}};
  box.initial = {3, -3, 0};
  box.goal = Pose2{-3, 3, 0};
  scene.objects = {box};
  const CheckReport report = check(scene);
  EXPECT_TRUE(find(report, "arms", "rest configurations collision-free").passed);
  EXPECT_TRUE(find(report, "box", "initial graspable").passed);
  const CheckResult r = find(report, "box", "goal graspable");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("collides with another arm"));
  EXPECT_THAT(r.detail, HasSubstr("LEFT with RIGHT"));
  ASSERT_EQ(report.failures().size(), 1u) << ::testing::PrintToString(failedSubjects(report));
}

TEST(PreliminaryChecksTest, ArmsCollidingAtRest) {
  Scene scene = koga();
  // Both arms stretched straight along the diagonal, towards each other: 2 x 17 > 21.6 apart.
  const Vec2 d = scene.arms[1].base - scene.arms[0].base;
  scene.arms[0].rest = {std::atan2(d.y(), d.x()), 0.0, 0.0};
  scene.arms[1].rest = {std::atan2(-d.y(), -d.x()), 0.0, 0.0};
  const CheckReport report = check(scene);
  EXPECT_FALSE(report.passed());
  const CheckResult r = find(report, "arms", "rest configurations collision-free");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("ARM_1"));
  EXPECT_THAT(r.detail, HasSubstr("ARM_2"));
  EXPECT_THAT(r.detail, HasSubstr("collides"));
}

TEST(PreliminaryChecksTest, MissingGoal) {
  Scene scene = koga();
  scene.objects[scene.objectIndex("OBJ_2")].goal.reset();
  const CheckReport report = check(scene);
  EXPECT_FALSE(report.passed());
  const CheckResult r = find(report, "OBJ_2", "goal defined");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.detail, HasSubstr("no goal pose"));
  // Nothing else is checked of the missing goal, and the rest still passes.
  EXPECT_FALSE(hasResult(report, "OBJ_2", "goal collision-free"));
  EXPECT_FALSE(hasResult(report, "OBJ_2", "goal graspable"));
  EXPECT_TRUE(find(report, "OBJ_2", "initial graspable").passed);
  ASSERT_EQ(report.failures().size(), 1u) << ::testing::PrintToString(failedSubjects(report));
  EXPECT_FALSE(hasResult(report, "OBJ_1", "goal defined"));
}

TEST(PreliminaryChecksTest, SceneWithoutArmsChecksPlacementsOnly) {
  Scene scene = koga();
  scene.arms.clear();
  const CheckReport report = check(scene);
  EXPECT_TRUE(report.passed()) << ::testing::PrintToString(failedSubjects(report));
  EXPECT_FALSE(hasResult(report, "arms", "rest configurations collision-free"));
  EXPECT_FALSE(hasResult(report, "OBJ_1", "goal graspable"));
  EXPECT_EQ(report.results.size(), 3u * 2u * 2u);
}

}  // namespace
}  // namespace mamp
