// SweptMotionValidator, through the spaces planning_spaces.h builds: a motion is checked densely
// enough that no point of the moving body travels more than the collision step between checks,
// so thin obstacles between two valid states are caught, for translations, rotations and arm
// motions alike; free motions pass; the lastValid overload reports where a motion stops.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/swept_motion_validator.h"

namespace mamp {
namespace {

namespace ob = ompl::base;

/// An OMPL state owned for the scope of a test.
class State {
 public:
  explicit State(const ob::SpaceInformationPtr& si) : si_(si), state_(si->allocState()) {}
  ~State() { si_->freeState(state_); }
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ob::State* get() const { return state_; }

 private:
  ob::SpaceInformationPtr si_;
  ob::State* state_;
};

Polygon box(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

/// A 10 x 10 workspace split by a wall 0.05 thick at x = 5, with a 0.04 post at (4.3, 2), a small
/// square (0.3 wide) and a thin bar (4 long, 0.1 wide).
SceneGeometryPtr wallScene() {
  Scene scene;
  scene.name = "wall";
  scene.workspace = {{0, 0}, {10, 10}};
  scene.obstacles = {{"wall", box(4.975, 4.0, 5.025, 10.0)}, {"post", box(4.28, 1.98, 4.32, 2.02)}};
  MovableObject square;
  square.name = "square";
  square.polygon = box(-0.15, -0.15, 0.15, 0.15);
  square.grasps = {{0, 0}};
  square.initial = {3, 5, 0};
  MovableObject bar = square;
  bar.name = "bar";
  bar.polygon = box(-2.0, -0.05, 2.0, 0.05);
  bar.initial = {2.5, 2, 0.2};
  scene.objects = {square, bar};
  return std::make_shared<const SceneGeometry>(scene, 0.0);  // no clearance: exact contact points
}

std::shared_ptr<SweptMotionValidator> sweptValidator(const ob::SpaceInformationPtr& si) {
  auto validator = std::dynamic_pointer_cast<SweptMotionValidator>(si->getMotionValidator());
  EXPECT_TRUE(validator) << "the space does not use the swept motion validator";
  return validator;
}

TEST(SweptMotionValidatorTest, ObjectMotionThroughAThinWallIsRejected) {
  const auto geometry = wallScene();
  const auto si = makeObjectSpaceInformation(geometry, 0, {}, SpaceSettings{});
  const auto validator = sweptValidator(si);
  ASSERT_TRUE(validator);
  EXPECT_DOUBLE_EQ(validator->maxStep(), 0.1);  // 1 % of the 10 x 10 workspace
  State a(si), b(si), c(si);
  setPose(a.get(), {3, 5, 0});
  setPose(b.get(), {7, 5, 0});
  setPose(c.get(), {3, 8, 0.5});
  ASSERT_TRUE(si->isValid(a.get()));
  ASSERT_TRUE(si->isValid(b.get()));
  ASSERT_TRUE(si->isValid(c.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
  EXPECT_FALSE(si->checkMotion(b.get(), a.get()));
  EXPECT_FALSE(si->checkMotion(c.get(), b.get()));
  // A free motion on the same side of the wall, with a turn.
  EXPECT_TRUE(si->checkMotion(a.get(), c.get()));
  EXPECT_TRUE(si->checkMotion(c.get(), a.get()));
  // Below the wall's end the way is free.
  State low(si), across(si);
  setPose(low.get(), {3, 3.5, 0});
  setPose(across.get(), {7, 3.5, 0});
  EXPECT_TRUE(si->checkMotion(low.get(), across.get()));
}

TEST(SweptMotionValidatorTest, ARotationSweepingThroughAPostIsRejected) {
  // The bar turns about its middle (2.5, 2) from +0.2 to -0.2 rad: its end sweeps past the post
  // at (4.3, 2), which neither end pose touches. Only the rotation moves it, so only an angular
  // displacement bound catches this.
  const auto geometry = wallScene();
  const auto si = makeObjectSpaceInformation(geometry, 1, {}, SpaceSettings{});
  State from(si), to(si), around(si);
  setPose(from.get(), {2.5, 2, 0.2});
  setPose(to.get(), {2.5, 2, -0.2});
  setPose(around.get(), {2.5, 2, 0.6});
  ASSERT_TRUE(si->isValid(from.get()));
  ASSERT_TRUE(si->isValid(to.get()));
  ASSERT_TRUE(si->isValid(around.get()));
  EXPECT_FALSE(si->checkMotion(from.get(), to.get()));
  EXPECT_TRUE(si->checkMotion(from.get(), around.get()));
  // The bound: the bar's end moves 2 * 0.4 = 0.8, so at least 8 steps of 0.1.
  EXPECT_GE(sweptValidator(si)->stepCount(from.get(), to.get()), 8u);
}

// Bisecting checks the same states in another order, so it must give the same answer on every
// motion: random motions of the bar among the thin wall and the post, many of them refused by a
// state between two valid ends; then the turn whose only contact is a short sweep past the post.
TEST(SweptMotionValidatorTest, BisectingAgreesWithTheWalkOnRandomMotions) {
  const auto geometry = wallScene();
  const auto si = makeObjectSpaceInformation(geometry, 1, {}, SpaceSettings{});
  const auto validator = sweptValidator(si);
  ASSERT_TRUE(validator);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.5, 9.5), y(0.5, 9.5), theta(-kPi, kPi);
  State a(si), b(si);
  int compared = 0, blockedInside = 0;
  while (compared < 1000) {
    setPose(a.get(), {x(rng), y(rng), theta(rng)});
    setPose(b.get(), {x(rng), y(rng), theta(rng)});
    if (!si->isValid(a.get())) continue;
    const bool walked = validator->checkMotion(a.get(), b.get());
    ASSERT_EQ(validator->checkMotionBisecting(a.get(), b.get()), walked) << "motion " << compared;
    ++compared;
    // Refused with both ends valid: the states between decided it.
    blockedInside += !walked && si->isValid(b.get()) ? 1 : 0;
  }
  EXPECT_GT(blockedInside, 100);
  EXPECT_LT(blockedInside, 900);
  // The turn whose end sweeps through the post, which neither end touches.
  setPose(a.get(), {2.5, 2, 0.2});
  setPose(b.get(), {2.5, 2, -0.2});
  EXPECT_FALSE(validator->checkMotionBisecting(a.get(), b.get()));
}

TEST(SweptMotionValidatorTest, StepCountGrowsWithDistanceAndRotation) {
  const auto geometry = wallScene();
  const auto si = makeObjectSpaceInformation(geometry, 0, {}, SpaceSettings{});
  const auto validator = sweptValidator(si);
  ASSERT_TRUE(validator);
  const double step = validator->maxStep();
  const double radius = geometry->objectShape(0).boundingRadius();
  State a(si), b(si);
  setPose(a.get(), {1, 1, 0});
  setPose(b.get(), {1, 1, 0});
  EXPECT_EQ(validator->stepCount(a.get(), b.get()), 1u);  // no motion: one step
  unsigned int previous = 1;
  for (double d : {0.05, 0.5, 1.0, 2.0, 4.0, 8.0}) {
    setPose(b.get(), {1 + d * 0.6, 1 + d * 0.8, 0});
    const unsigned int n = validator->stepCount(a.get(), b.get());
    EXPECT_GE(n, previous) << d;
    EXPECT_GE(n * step, d - 1e-9) << d;        // no sub-step longer than the step
    EXPECT_LE((n - 1) * step, d + 1e-9) << d;  // and not needlessly many
    previous = n;
  }
  EXPECT_GE(previous, 80u);
  // A pure rotation moves the corners by radius * angle.
  setPose(b.get(), {1, 1, 2.0});
  const unsigned int turning = validator->stepCount(a.get(), b.get());
  EXPECT_GE(turning * step, radius * 2.0 - 1e-9);
  EXPECT_LE((turning - 1) * step, radius * 2.0 + 1e-9);
  // Rotations take the short way round: -3 to +3 is 0.28 rad, not 6.
  setPose(a.get(), {1, 1, -3.0});
  setPose(b.get(), {1, 1, 3.0});
  EXPECT_LE(validator->stepCount(a.get(), b.get()) * step, radius * (kTwoPi - 6.0) + step + 1e-9);
}

TEST(SweptMotionValidatorTest, CollisionStepSettingIsUsed) {
  const auto geometry = wallScene();
  SpaceSettings fine;
  fine.collisionStep = 0.01;
  SpaceSettings coarse;
  coarse.collisionStep = 10.0;
  const auto siFine = makeObjectSpaceInformation(geometry, 0, {}, fine);
  const auto siCoarse = makeObjectSpaceInformation(geometry, 0, {}, coarse);
  EXPECT_DOUBLE_EQ(sweptValidator(siFine)->maxStep(), 0.01);
  EXPECT_DOUBLE_EQ(sweptValidator(siCoarse)->maxStep(), 10.0);
  State a(siFine), b(siFine);
  setPose(a.get(), {3, 5, 0});
  setPose(b.get(), {7, 5, 0});
  const unsigned int fineSteps = sweptValidator(siFine)->stepCount(a.get(), b.get());
  EXPECT_GE(fineSteps, 400u);
  EXPECT_LE(fineSteps, 401u);
  EXPECT_FALSE(siFine->checkMotion(a.get(), b.get()));
  // A step longer than the motion checks the end state only, and the wall slips through: the
  // step is what makes the check sound.
  EXPECT_EQ(sweptValidator(siCoarse)->stepCount(a.get(), b.get()), 1u);
  EXPECT_TRUE(siCoarse->checkMotion(a.get(), b.get()));
}

TEST(SweptMotionValidatorTest, LastValidReportsWhereABlockedMotionStops) {
  const auto geometry = wallScene();
  const auto si = makeObjectSpaceInformation(geometry, 0, {}, SpaceSettings{});
  const auto validator = sweptValidator(si);
  State a(si), b(si), last(si), next(si);
  setPose(a.get(), {3, 5, 0});
  setPose(b.get(), {7, 5, 0});
  std::pair<ob::State*, double> lastValid{last.get(), -1.0};
  EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
  EXPECT_GE(lastValid.second, 0.0);
  EXPECT_LT(lastValid.second, 1.0);
  // The square first touches the wall when its centre reaches x = 4.975 - 0.15 = 4.825, i.e. at
  // (4.825 - 3) / 4 of the way; the last valid state is at most one step (0.1 / 4) before it.
  const double contact = (4.825 - 3.0) / 4.0;
  EXPECT_LE(lastValid.second, contact);
  EXPECT_GE(lastValid.second, contact - 0.1 / 4.0 - 1e-9);
  EXPECT_TRUE(si->isValid(last.get()));
  EXPECT_NEAR(poseOf(last.get()).x, 3.0 + 4.0 * lastValid.second, 1e-9);
  // The next checked state is the first invalid one.
  const unsigned int n = validator->stepCount(a.get(), b.get());
  si->getStateSpace()->interpolate(a.get(), b.get(), lastValid.second + 1.0 / n, next.get());
  EXPECT_FALSE(si->isValid(next.get()));
  // Without a state to fill, only the fraction is reported.
  std::pair<ob::State*, double> fractionOnly{nullptr, -1.0};
  EXPECT_FALSE(si->checkMotion(a.get(), b.get(), fractionOnly));
  EXPECT_DOUBLE_EQ(fractionOnly.second, lastValid.second);
  // A free motion passes the same overload.
  State c(si);
  setPose(c.get(), {3, 8, 0.5});
  std::pair<ob::State*, double> unused{last.get(), -1.0};
  EXPECT_TRUE(si->checkMotion(a.get(), c.get(), unused));
  // A motion into an invalid end stops before it.
  State inside(si);
  setPose(inside.get(), {5, 6, 0});
  ASSERT_FALSE(si->isValid(inside.get()));
  std::pair<ob::State*, double> toWall{last.get(), -1.0};
  EXPECT_FALSE(si->checkMotion(a.get(), inside.get(), toWall));
  EXPECT_GE(toWall.second, 0.0);
  EXPECT_LT(toWall.second, 1.0);
  EXPECT_TRUE(si->isValid(last.get()));
}

TEST(SweptMotionValidatorTest, ObjectsHeldStillAreObstaclesToo) {
  const auto geometry = wallScene();
  // The bar lies across the square's way, below the wall.
  const auto si =
      makeObjectSpaceInformation(geometry, 0, {{1, {5.0, 3.0, kPi / 2}}}, SpaceSettings{});
  State a(si), b(si);
  setPose(a.get(), {3, 3.5, 0});
  setPose(b.get(), {7, 3.5, 0});
  ASSERT_TRUE(si->isValid(a.get()));
  ASSERT_TRUE(si->isValid(b.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
  // Extra predicates are part of validity along the motion as well.
  const auto siPredicate = makeObjectSpaceInformation(
      geometry, 0, {}, SpaceSettings{}, {[](const Pose2& p) { return p.y > 3.4 || p.x < 4.0; }});
  State c(siPredicate), d(siPredicate);
  setPose(c.get(), {3, 3.0, 0});
  setPose(d.get(), {3, 3.8, 0});
  ASSERT_TRUE(siPredicate->isValid(c.get()));
  EXPECT_TRUE(siPredicate->checkMotion(c.get(), d.get()));
  // Both ends valid, the middle (x = 4.5, y = 3.25) not.
  setPose(d.get(), {6, 3.5, 0});
  ASSERT_TRUE(siPredicate->isValid(d.get()));
  EXPECT_FALSE(siPredicate->checkMotion(c.get(), d.get()));
}

/// Two arms of links 2, 2: A at the origin, B at (5, 0) stretched left to (1, 0).
SceneGeometryPtr armScene() {
  Scene scene;
  scene.name = "arms";
  scene.workspace = {{-5, -5}, {10, 5}};
  Arm a;
  a.name = "A";
  a.base = {0, 0};
  a.link1 = 2;
  a.link2 = 2;
  a.linkWidth = 0.2;
  a.rest = {kPi / 2, 0, 0};
  Arm b = a;
  b.name = "B";
  b.base = {5, 0};
  b.rest = {kPi, 0, 0};
  scene.arms = {a, b};
  return std::make_shared<const SceneGeometry>(scene, 0.0);  // no clearance: exact contact points
}

TEST(SweptMotionValidatorTest, ArmMotionSweepingThroughAnotherArmIsRejected) {
  const auto geometry = armScene();
  const auto si = makeArmSpaceInformation(geometry, 0, geometry->restConfigs(), SpaceSettings{});
  const auto validator = sweptValidator(si);
  ASSERT_TRUE(validator);
  State up(si), down(si), upLeft(si), downLeft(si), right(si);
  setArmConfig(up.get(), {1.4, 0, 0});
  setArmConfig(down.get(), {-1.4, 0, 0});
  setArmConfig(upLeft.get(), {1.8, 0, 0});
  setArmConfig(downLeft.get(), {-1.8, 0, 0});
  setArmConfig(right.get(), {0, 0, 0});
  ASSERT_TRUE(si->isValid(up.get()));
  ASSERT_TRUE(si->isValid(down.get()));
  ASSERT_TRUE(si->isValid(upLeft.get()));
  ASSERT_TRUE(si->isValid(downLeft.get()));
  ASSERT_FALSE(si->isValid(right.get()));  // pointing at B
  // 1.4 -> -1.4 turns through 0, across B; 1.8 -> -1.8 turns the short way, through pi.
  EXPECT_FALSE(si->checkMotion(up.get(), down.get()));
  EXPECT_TRUE(si->checkMotion(upLeft.get(), downLeft.get()));
  // The wrist joint moves no link: spinning it is one step and free.
  State spun(si);
  setArmConfig(spun.get(), {1.4, 0, 3.0});
  EXPECT_EQ(validator->stepCount(up.get(), spun.get()), 1u);
  EXPECT_TRUE(si->checkMotion(up.get(), spun.get()));
  // Steps follow the links' displacement bound: 4 * 2.8 = 11.2 for the base joint turning 2.8.
  const Arm& arm = geometry->scene().arms[0];
  const double bound = maxLinkDisplacement(arm, {1.4, 0, 0}, {-1.4, 0, 0});
  const unsigned int n = validator->stepCount(up.get(), down.get());
  EXPECT_GE(n * validator->maxStep(), bound - 1e-9);
  EXPECT_LE((n - 1) * validator->maxStep(), bound + 1e-9);
  std::pair<ob::State*, double> lastValid{nullptr, -1.0};
  EXPECT_FALSE(si->checkMotion(up.get(), down.get(), lastValid));
  EXPECT_GE(lastValid.second, 0.0);
  EXPECT_LT(lastValid.second, 0.5);  // stopped before pointing at B, halfway
  // With B moved away the same motion is free.
  auto others = geometry->restConfigs();
  others[1] = {kPi / 2, 0, 0};
  const auto siClear = makeArmSpaceInformation(geometry, 0, others, SpaceSettings{});
  State up2(siClear), down2(siClear);
  setArmConfig(up2.get(), {1.4, 0, 0});
  setArmConfig(down2.get(), {-1.4, 0, 0});
  EXPECT_TRUE(siClear->checkMotion(up2.get(), down2.get()));
}

}  // namespace
}  // namespace mamp
