// The plan validator: hand-built plans that are valid by construction validate; copies broken
// one rule at a time report exactly that rule's violation kind.
#include "mamp/sequencing/plan_validator.h"

#include <chrono>
#include <cstdlib>
#include <iostream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/exact_geometry.h"
#include "mamp/sequencing/plan_io.h"
#include "sequencing/plan_builder.h"

namespace mamp {
namespace {

using sequencing::validatePlan;
using sequencing::ValidationOptions;
using sequencing::ValidationReport;
using sequencing::Violation;
using sequencing::ViolationKind;
using test::oneArmPlan;
using test::OneArmVariant;
using test::twoArmPlan;
using test::TwoArmVariant;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kOneArmStep = 0.05;
constexpr double kTwoArmStep = 0.1;

std::string describe(const ValidationReport& report) {
  std::string out = report.summary() + "\n";
  for (const auto& v : report.violations) out += "  " + sequencing::formatViolation(v) + "\n";
  return out;
}

/// The report has violations of exactly these kinds (and at least one of each).
void expectOnlyKinds(const ValidationReport& report, const std::vector<ViolationKind>& kinds) {
  EXPECT_EQ(report.kinds(), kinds) << describe(report);
  EXPECT_FALSE(report.valid());
}

const Violation* firstOf(const ValidationReport& report, ViolationKind kind) {
  for (const auto& v : report.violations)
    if (v.kind == kind) return &v;
  return nullptr;
}

class OneArmPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = test::loadTestScene("plan_one_arm.yaml");
    plan_ = oneArmPlan(scene_, kOneArmStep);
    // Frames of the carry: held, away from the grasp and release frames.
    for (std::size_t k = 0; k < plan_.frames.size(); ++k)
      if (plan_.frames[k].holding[0]) held_.push_back(static_cast<int>(k));
    ASSERT_GT(held_.size(), 40u);
    firstHeld_ = held_.front();
    middle_ = held_[held_.size() / 2];
  }

  Scene scene_;
  sequencing::Plan plan_;
  std::vector<int> held_;
  int firstHeld_ = 0;
  int middle_ = 0;
};

TEST_F(OneArmPlanTest, HandBuiltPlanIsValid) {
  const ValidationReport report = validatePlan(scene_, plan_);
  EXPECT_TRUE(report.valid()) << describe(report);
  EXPECT_EQ(report.total, 0u);
  EXPECT_EQ(report.framesChecked, plan_.frames.size());
  // The interpolated states between frames are checked too.
  EXPECT_GT(report.statesChecked, 2 * plan_.frames.size());
  EXPECT_EQ(report.summary(), "no violations");
  // The plan has the shape the tests rely on: grasp, carry, release, rest.
  ASSERT_EQ(plan_.events.size(), 2u);
  EXPECT_EQ(plan_.events[0].type, sequencing::EventType::Grasp);
  EXPECT_EQ(plan_.events[1].type, sequencing::EventType::Release);
}

TEST_F(OneArmPlanTest, ObjectThroughAnObstacle) {
  OneArmVariant variant;
  variant.waypoints = {{5.0, 5.0, 0.0}};  // into the fence hanging from the top
  const ValidationReport report = validatePlan(scene_, oneArmPlan(scene_, kOneArmStep, variant));
  expectOnlyKinds(report, {ViolationKind::ObjectObstacleCollision});
  const Violation* v = firstOf(report, ViolationKind::ObjectObstacleCollision);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("puck", "fence"));
  // One continuous contact: merged into a single violation spanning its time.
  EXPECT_EQ(report.count(ViolationKind::ObjectObstacleCollision), 1u);
  EXPECT_GT(v->tEnd, v->t);
  EXPECT_GT(v->occurrences, 1u);
}

TEST_F(OneArmPlanTest, ThinObstacleBetweenTwoCollisionFreeFramesIsFound) {
  // max_step 3: the jump from x = 4 to x = 6 at y = 5.5, across the 0.1-thick fence, is one
  // frame interval that satisfies the density rule.
  const double maxStep = 3.0;
  OneArmVariant variant;
  variant.waypoints = {{4.0, 5.5, 0.0}, {6.0, 5.5, 0.0}};
  variant.waypointSteps = {0, 1};
  const sequencing::Plan plan = oneArmPlan(scene_, maxStep, variant);
  // Find the jump and make sure neither end touches the fence.
  int jump = -1;
  for (std::size_t k = 0; k + 1 < plan.frames.size(); ++k)
    if (plan.frames[k].objects[0].x == 4.0 && plan.frames[k + 1].objects[0].x == 6.0)
      jump = static_cast<int>(k);
  ASSERT_GE(jump, 0);
  const Polygon& fence = scene_.obstacles[0].polygon;
  const Polygon& puck = scene_.objects[0].polygon;
  EXPECT_FALSE(exact::polygonsIntersect(transformed(puck, plan.frames[jump].objects[0]), fence));
  EXPECT_FALSE(
      exact::polygonsIntersect(transformed(puck, plan.frames[jump + 1].objects[0]), fence));

  const ValidationReport report = validatePlan(scene_, plan);
  expectOnlyKinds(report, {ViolationKind::ObjectObstacleCollision});
  const Violation* v = firstOf(report, ViolationKind::ObjectObstacleCollision);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->frame, jump);
  EXPECT_GT(v->t, plan.frames[jump].t);
  EXPECT_LT(v->t, plan.frames[jump + 1].t);
  EXPECT_THAT(v->message, HasSubstr("between frames " + std::to_string(jump)));
}

TEST_F(OneArmPlanTest, AHugeMaxStepDoesNotCoarsenTheChecksBetweenFrames) {
  // Every move in one frame and "max_step": 1000, so the density rule holds. The puck jumps from
  // x = 4 to x = 6 at y = 5.5, through the 0.1-thick fence; neither frame touches it. The checks
  // between frames are as fine as for the scene's default step (1 % of the 7-unit shorter side)
  // whatever max_step the plan declares, and find the collision.
  const double maxStep = 1000.0;
  OneArmVariant variant;
  variant.waypoints = {{4.0, 5.5, 0.0}, {6.0, 5.5, 0.0}};
  variant.waypointSteps = {1, 1};
  const sequencing::Plan plan = oneArmPlan(scene_, maxStep, variant);
  ASSERT_LT(plan.frames.size(), 12u);
  int jump = -1;
  for (std::size_t k = 0; k + 1 < plan.frames.size(); ++k)
    if (plan.frames[k].objects[0].x == 4.0 && plan.frames[k + 1].objects[0].x == 6.0)
      jump = static_cast<int>(k);
  ASSERT_GE(jump, 0);
  const Polygon& fence = scene_.obstacles[0].polygon;
  const Polygon& puck = scene_.objects[0].polygon;
  for (const auto& f : plan.frames)
    ASSERT_FALSE(exact::polygonsIntersect(transformed(puck, f.objects[0]), fence));

  const ValidationReport report = validatePlan(scene_, plan);
  expectOnlyKinds(report, {ViolationKind::ObjectObstacleCollision});
  const Violation* v = firstOf(report, ViolationKind::ObjectObstacleCollision);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("puck", "fence"));
  EXPECT_EQ(v->frame, jump);
  EXPECT_THAT(v->message, HasSubstr("between frames " + std::to_string(jump) + " and "));
  // The 2-unit jump alone takes at least 2 / (0.25 * 0.07) sub-steps.
  EXPECT_GT(report.statesChecked, plan.frames.size() + static_cast<std::size_t>(2 / 0.0175));

  // The same plan with an honest max_step is reported for its density, and the collision found
  // the same way.
  sequencing::Plan honest = plan;
  honest.maxStep = kOneArmStep;
  const ValidationReport honestReport = validatePlan(scene_, honest);
  EXPECT_EQ(honestReport.kinds(),
            (std::vector<ViolationKind>{ViolationKind::ObjectObstacleCollision,
                                        ViolationKind::FrameDensity}))
      << describe(honestReport);
}

/// The fastest any joint turns between consecutive frames (rad/s).
double largestJointSpeed(const sequencing::Plan& plan) {
  double largest = 0.0;
  for (std::size_t k = 0; k + 1 < plan.frames.size(); ++k)
    for (std::size_t a = 0; a < plan.frames[k].arms.size(); ++a)
      for (int j = 0; j < 3; ++j)
        largest = std::max(largest, std::abs(angleDifference(plan.frames[k].arms[a][j],
                                                             plan.frames[k + 1].arms[a][j])) /
                                        (plan.frames[k + 1].t - plan.frames[k].t));
  return largest;
}

TEST_F(OneArmPlanTest, JointSpeedIsCheckedAgainstTheDeclaredMaxJointSpeed) {
  // Not declared (0, as in files written before the field): not checked.
  ASSERT_EQ(plan_.maxJointSpeed, 0.0);
  EXPECT_TRUE(validatePlan(scene_, plan_).valid());
  const double fastest = largestJointSpeed(plan_);
  ASSERT_GT(fastest, 0.0);
  plan_.maxJointSpeed = fastest;
  EXPECT_TRUE(validatePlan(scene_, plan_).valid()) << describe(validatePlan(scene_, plan_));
  plan_.maxJointSpeed = fastest * (1 - 1e-6);
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::JointSpeed});
  const Violation* v = firstOf(report, ViolationKind::JointSpeed);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("arm"));
  EXPECT_THAT(v->message, HasSubstr(" rad/s between frames "));
  EXPECT_THAT(v->message, HasSubstr("(max_joint_speed "));
  EXPECT_EQ(report.summary().find("joint speed") != std::string::npos, true) << report.summary();

  // Frames 1e-9 s apart late in a long plan: rounding of the times is allowed for.
  sequencing::Plan close = plan_;
  close.maxJointSpeed = 1.0;
  for (auto& f : close.frames) f.t = 1e4 + f.t * 1e3;  // slow enough everywhere
  close.frames.front().t = 0.0;
  close.makespan = close.frames.back().t;
  for (auto& e : close.events) e.t = 1e4 + e.t * 1e3;
  ASSERT_TRUE(validatePlan(scene_, close).valid()) << describe(validatePlan(scene_, close));
  sequencing::PlanFrame copy = close.frames[middle_];
  copy.t += 1e-9;
  copy.arms[0][0] += 1e-9;  // exactly 1 rad/s, up to the rounding of t near 1e4
  close.frames.insert(close.frames.begin() + middle_ + 1, copy);
  // (The copy sits 1e-9 s after its frame: the frames around it stay as slow as before.)
  const ValidationReport closeReport = validatePlan(scene_, close);
  EXPECT_EQ(closeReport.count(ViolationKind::JointSpeed), 0u) << describe(closeReport);
  close.frames[middle_ + 1].arms[0][0] += 1e-9;  // 2 rad/s
  EXPECT_EQ(validatePlan(scene_, close).count(ViolationKind::JointSpeed), 1u);

  plan_.maxJointSpeed = -1.0;
  EXPECT_EQ(validatePlan(scene_, plan_).kinds(),
            std::vector<ViolationKind>{ViolationKind::MalformedPlan});
}

TEST_F(OneArmPlanTest, ObjectMovingWhileNotHeld) {
  // Nudge the puck in one frame of the approach, before the grasp.
  const int k = firstHeld_ / 2;
  ASSERT_GT(k, 0);
  plan_.frames[k].objects[0].x += 0.01;
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::UnheldMotion});
  const Violation* v = firstOf(report, ViolationKind::UnheldMotion);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("puck"));
  EXPECT_THAT(v->message, HasSubstr("while no arm holds it"));
  EXPECT_EQ(v->frame, k - 1);
}

TEST_F(OneArmPlanTest, ObjectTurningInTheGrip) {
  // Turn the puck about the grasp point for a few frames: the wrist stays on the grasp point, the
  // grip angle does not.
  const double delta = 0.004;
  const Vec2 grasp = scene_.objects[0].grasps[0];
  for (int k = middle_; k < middle_ + 5; ++k) {
    Pose2& pose = plan_.frames[k].objects[0];
    const Vec2 point = transformPoint(pose, grasp);
    pose.theta += delta;
    const Vec2 origin = point - rotate(grasp, pose.theta);
    pose.x = origin.x();
    pose.y = origin.y();
  }
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::GripRotation});
  const Violation* v = firstOf(report, ViolationKind::GripRotation);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("arm", "puck"));
  EXPECT_EQ(v->frame, middle_);
  EXPECT_EQ(v->occurrences, 5u);
}

TEST_F(OneArmPlanTest, WristOffTheGraspPoint) {
  for (int k = middle_; k < middle_ + 3; ++k) plan_.frames[k].objects[0].y += 0.002;
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::WristOffGrasp});
  const Violation* v = firstOf(report, ViolationKind::WristOffGrasp);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("arm", "puck"));
  EXPECT_NEAR(v->t, plan_.frames[middle_].t, 1e-12);
}

TEST_F(OneArmPlanTest, WristWithinToleranceOfTheGraspPointIsAccepted) {
  // 1e-6 relative to the 10-unit workspace: 1e-5 absolute.
  plan_.frames[middle_].objects[0].y += 5e-6;
  EXPECT_TRUE(validatePlan(scene_, plan_).valid());
  plan_.frames[middle_].objects[0].y += 1e-5;
  expectOnlyKinds(validatePlan(scene_, plan_), {ViolationKind::WristOffGrasp});
}

/// The largest displacement of an elbow, a wrist or an object vertex between consecutive frames.
double largestStep(const Scene& scene, const sequencing::Plan& plan) {
  double largest = 0.0;
  for (std::size_t k = 0; k + 1 < plan.frames.size(); ++k) {
    const auto& f0 = plan.frames[k];
    const auto& f1 = plan.frames[k + 1];
    for (std::size_t a = 0; a < scene.arms.size(); ++a) {
      const ArmPose p0 = forwardKinematics(scene.arms[a], f0.arms[a]);
      const ArmPose p1 = forwardKinematics(scene.arms[a], f1.arms[a]);
      largest = std::max({largest, (p1.elbow - p0.elbow).norm(), (p1.wrist - p0.wrist).norm()});
    }
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const Polygon w0 = transformed(scene.objects[o].polygon, f0.objects[o]);
      const Polygon w1 = transformed(scene.objects[o].polygon, f1.objects[o]);
      for (std::size_t i = 0; i < w0.size(); ++i)
        largest = std::max(largest, (w1.vertices[i] - w0.vertices[i]).norm());
    }
  }
  return largest;
}

TEST_F(OneArmPlanTest, FramesTooSparse) {
  // Keep one frame in four of the first half of the carry.
  sequencing::Plan sparse = plan_;
  sparse.frames.clear();
  for (std::size_t k = 0; k < plan_.frames.size(); ++k) {
    const bool inCarry = static_cast<int>(k) > firstHeld_ + 2 && static_cast<int>(k) < middle_;
    if (!inCarry || k % 4 == 0) sparse.frames.push_back(plan_.frames[k]);
  }
  ASSERT_GT(largestStep(scene_, sparse), kOneArmStep);
  const ValidationReport report = validatePlan(scene_, sparse);
  expectOnlyKinds(report, {ViolationKind::FrameDensity});
  const Violation* v = firstOf(report, ViolationKind::FrameDensity);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->message, HasSubstr("max_step 0.05"));
}

TEST_F(OneArmPlanTest, DensityBoundIsTheLargestPointDisplacement) {
  const double largest = largestStep(scene_, plan_);
  ASSERT_LE(largest, 0.8 * kOneArmStep + 1e-12);  // the builder's margin
  sequencing::Plan tight = plan_;
  tight.maxStep = largest;
  EXPECT_TRUE(validatePlan(scene_, tight).valid()) << describe(validatePlan(scene_, tight));
  tight.maxStep = largest * (1 - 1e-6);
  const ValidationReport report = validatePlan(scene_, tight);
  expectOnlyKinds(report, {ViolationKind::FrameDensity});
}

TEST_F(OneArmPlanTest, WrongFinalPose) {
  OneArmVariant variant;
  variant.goalOffset = {0.05, 0.0, 0.0};
  const ValidationReport report = validatePlan(scene_, oneArmPlan(scene_, kOneArmStep, variant));
  expectOnlyKinds(report, {ViolationKind::FinalPose});
  const Violation* v = firstOf(report, ViolationKind::FinalPose);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("puck"));
  EXPECT_THAT(v->message, HasSubstr("not at its goal"));
}

TEST_F(OneArmPlanTest, ArmNotAtRestAtTheEnd) {
  OneArmVariant variant;
  variant.restOffset = {0.0, 0.0, 0.01};  // the wrist joint only
  const ValidationReport report = validatePlan(scene_, oneArmPlan(scene_, kOneArmStep, variant));
  expectOnlyKinds(report, {ViolationKind::FinalArmState});
  EXPECT_THAT(firstOf(report, ViolationKind::FinalArmState)->message,
              HasSubstr("not at its rest configuration"));
}

TEST_F(OneArmPlanTest, RestIsComparedModuloTwoPi) {
  for (double& q : plan_.frames.back().arms[0]) q += 2 * kPi;
  EXPECT_TRUE(validatePlan(scene_, plan_).valid()) << describe(validatePlan(scene_, plan_));
}

TEST_F(OneArmPlanTest, StillHoldingAtTheEnd) {
  // Cut the plan right after the carry: the arm holds the puck at its goal, away from rest.
  plan_.frames.resize(held_.back() + 1);
  plan_.events.resize(1);
  plan_.makespan = plan_.frames.back().t;
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::FinalArmState});
  EXPECT_EQ(report.count(ViolationKind::FinalArmState), 2u);  // away from rest, still holding
}

TEST_F(OneArmPlanTest, TimeGoingBackwards) {
  plan_.frames[middle_].t = plan_.frames[middle_ - 1].t - 0.01;
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::FrameTiming});
  EXPECT_EQ(firstOf(report, ViolationKind::FrameTiming)->frame, middle_);
}

TEST_F(OneArmPlanTest, RepeatedTimeIsNotStrictlyIncreasing) {
  plan_.frames[middle_].t = plan_.frames[middle_ - 1].t;
  expectOnlyKinds(validatePlan(scene_, plan_), {ViolationKind::FrameTiming});
}

TEST_F(OneArmPlanTest, FirstFrameNotAtZeroAndMakespanMismatch) {
  plan_.makespan += 1.0;
  ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::FrameTiming});
  EXPECT_THAT(firstOf(report, ViolationKind::FrameTiming)->message, HasSubstr("makespan"));
  plan_.makespan -= 1.0;
  for (auto& f : plan_.frames) f.t += 0.5;
  for (auto& e : plan_.events) e.t += 0.5;
  plan_.makespan += 0.5;
  report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::FrameTiming});
  EXPECT_THAT(firstOf(report, ViolationKind::FrameTiming)->message, HasSubstr("not at 0"));
}

TEST_F(OneArmPlanTest, HoldChangeWithoutAnEvent) {
  plan_.events.erase(plan_.events.begin());  // the grasp
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::MissingEvent});
  const Violation* v = firstOf(report, ViolationKind::MissingEvent);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("arm", "puck"));
  EXPECT_THAT(v->message, HasSubstr("takes hold"));
  EXPECT_EQ(v->frame, firstHeld_ - 1);
}

TEST_F(OneArmPlanTest, EventMustNameTheArmAndFallInTheInterval) {
  // A release event that does not list the arm in "from" does not justify letting go.
  sequencing::Plan plan = plan_;
  plan.events[1].fromArms.clear();
  expectOnlyKinds(validatePlan(scene_, plan), {ViolationKind::MissingEvent});
  // Nor does one outside the two frames' interval.
  plan = plan_;
  plan.events[1].t -= 0.2;
  expectOnlyKinds(validatePlan(scene_, plan), {ViolationKind::MissingEvent});
  // Nor a grasp event for letting go.
  plan = plan_;
  plan.events[1].type = sequencing::EventType::Grasp;
  plan.events[1].toArms = plan.events[1].fromArms;
  expectOnlyKinds(validatePlan(scene_, plan), {ViolationKind::MissingEvent});
  // Any of release, handoff, swap, regrasp naming the arm in "from" does.
  plan = plan_;
  plan.events[1].type = sequencing::EventType::Regrasp;
  EXPECT_TRUE(validatePlan(scene_, plan).valid());
}

TEST_F(OneArmPlanTest, HoldInTheFirstFrameNeedsAnEventAtZero) {
  // Start the plan at the grasp frame (shifted to t = 0): the hold exists from the start.
  sequencing::Plan plan = plan_;
  plan.frames.erase(plan.frames.begin(), plan.frames.begin() + firstHeld_);
  const double t0 = plan.frames.front().t;
  for (auto& f : plan.frames) f.t -= t0;
  for (auto& e : plan.events) e.t -= t0;
  plan.makespan -= t0;
  scene_.objects[0].initial = plan.frames.front().objects[0];
  EXPECT_TRUE(validatePlan(scene_, plan).valid()) << describe(validatePlan(scene_, plan));
  plan.events.erase(plan.events.begin());
  expectOnlyKinds(validatePlan(scene_, plan), {ViolationKind::MissingEvent});
}

TEST_F(OneArmPlanTest, EventsUnsortedOrOutsideTheMakespan) {
  sequencing::Plan plan = plan_;
  sequencing::PlanEvent late = plan.events[0];
  late.t = plan.makespan + 1.0;
  plan.events.push_back(late);
  ValidationReport report = validatePlan(scene_, plan);
  expectOnlyKinds(report, {ViolationKind::EventOrder});
  EXPECT_THAT(firstOf(report, ViolationKind::EventOrder)->message, HasSubstr("outside"));
  plan = plan_;
  plan.events.push_back(plan.events[0]);  // a grasp event again, after the release
  report = validatePlan(scene_, plan);
  expectOnlyKinds(report, {ViolationKind::EventOrder});
  EXPECT_THAT(firstOf(report, ViolationKind::EventOrder)->message, HasSubstr("sorted"));
}

TEST_F(OneArmPlanTest, ObjectLeavingTheWorkspace) {
  OneArmVariant variant;
  variant.waypoints = {{0.2, 3.0, 0.0}};  // the puck's left edge at x = -0.1
  const ValidationReport report = validatePlan(scene_, oneArmPlan(scene_, kOneArmStep, variant));
  expectOnlyKinds(report, {ViolationKind::OutsideWorkspace});
  EXPECT_THAT(firstOf(report, ViolationKind::OutsideWorkspace)->bodies, ElementsAre("puck"));
}

TEST_F(OneArmPlanTest, WrongInitialPose) {
  scene_.objects[0].initial.x += 0.01;
  const ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::InitialPose});
}

TEST_F(OneArmPlanTest, SequenceMustListEachObjectOnce) {
  plan_.sequence = {0, 0};
  ValidationReport report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::Sequence});
  EXPECT_THAT(firstOf(report, ViolationKind::Sequence)->message, HasSubstr("2 times"));
  plan_.sequence = {};
  report = validatePlan(scene_, plan_);
  expectOnlyKinds(report, {ViolationKind::Sequence});
  EXPECT_THAT(firstOf(report, ViolationKind::Sequence)->message, HasSubstr("does not list"));
}

TEST_F(OneArmPlanTest, MalformedPlansAreReportedNotCrashedOn) {
  sequencing::Plan plan = plan_;
  plan.frames[3].arms.clear();
  ValidationReport report = validatePlan(scene_, plan);
  expectOnlyKinds(report, {ViolationKind::MalformedPlan});
  plan = plan_;
  plan.frames[middle_].holding[0]->grasp = 7;
  expectOnlyKinds(validatePlan(scene_, plan), {ViolationKind::MalformedPlan});
  plan = plan_;
  plan.maxStep = 0.0;
  report = validatePlan(scene_, plan);
  EXPECT_EQ(report.count(ViolationKind::MalformedPlan), 1u) << describe(report);
  plan = plan_;
  plan.frames.clear();
  report = validatePlan(scene_, plan);
  EXPECT_EQ(report.count(ViolationKind::FrameTiming), 1u) << describe(report);
}

TEST_F(OneArmPlanTest, MaxViolationsLimitsTheListNotTheCounts) {
  // Remove the events and break the timing in many places: many separate violations.
  plan_.events.clear();
  for (std::size_t k = 2; k + 2 < plan_.frames.size(); k += 10)
    plan_.frames[k].t = plan_.frames[k - 1].t;
  ValidationOptions options;
  options.maxViolations = 3;
  const ValidationReport report = validatePlan(scene_, plan_, options);
  EXPECT_EQ(report.violations.size(), 3u);
  EXPECT_GT(report.total, 10u);
  EXPECT_EQ(report.count(ViolationKind::MissingEvent), 2u);
  EXPECT_EQ(report.count(ViolationKind::MissingEvent) + report.count(ViolationKind::FrameTiming),
            report.total);
  // Sorted by time.
  EXPECT_LE(report.violations[0].t, report.violations[1].t);
  EXPECT_LE(report.violations[1].t, report.violations[2].t);
}

TEST(ViolationFormat, PrintsTimeKindBodiesAndMessage) {
  Violation v;
  v.t = 12.3;
  v.tEnd = 13.05;
  v.kind = ViolationKind::ArmArmCollision;
  v.bodies = {"ARM_1", "ARM_2"};
  v.message = "link 2 of ARM_1 and link 1 of ARM_2 overlap";
  EXPECT_EQ(sequencing::formatViolation(v),
            "t=12.30  arm-arm collision  ARM_1 / ARM_2: link 2 of ARM_1 and link 1 of ARM_2 "
            "overlap (until t=13.05)");
  v.bodies.clear();
  v.tEnd = v.t;
  v.kind = ViolationKind::FrameTiming;
  v.message = "x";
  EXPECT_EQ(sequencing::formatViolation(v), "t=12.30  frame timing: x");
}

// ---------------------------------------------------------------------------------------------
// Two arms

class TwoArmPlanTest : public ::testing::Test {
 protected:
  void SetUp() override { scene_ = test::loadTestScene("plan_two_arms.yaml"); }
  Scene scene_;
};

TEST_F(TwoArmPlanTest, HandBuiltPlanIsValid) {
  const sequencing::Plan plan = twoArmPlan(scene_, kTwoArmStep);
  const ValidationReport report = validatePlan(scene_, plan);
  EXPECT_TRUE(report.valid()) << describe(report);
  // Both arms hold the bar at once.
  bool both = false;
  for (const auto& f : plan.frames) both = both || (f.holding[0] && f.holding[1]);
  EXPECT_TRUE(both);
}

TEST_F(TwoArmPlanTest, ArmArmCollision) {
  TwoArmVariant variant;
  variant.armsClash = true;
  const ValidationReport report = validatePlan(scene_, twoArmPlan(scene_, kTwoArmStep, variant));
  expectOnlyKinds(report, {ViolationKind::ArmArmCollision});
  const Violation* v = firstOf(report, ViolationKind::ArmArmCollision);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("left", "right"));
  EXPECT_THAT(v->message, HasSubstr("link 2 of left and link 2 of right overlap"));
}

TEST_F(TwoArmPlanTest, TwoArmObjectCarriedByOneArm) {
  TwoArmVariant variant;
  variant.barByLeftAlone = true;
  const ValidationReport report = validatePlan(scene_, twoArmPlan(scene_, kTwoArmStep, variant));
  expectOnlyKinds(report, {ViolationKind::TooFewHolders});
  const Violation* v = firstOf(report, ViolationKind::TooFewHolders);
  ASSERT_NE(v, nullptr);
  EXPECT_THAT(v->bodies, ElementsAre("bar", "left"));
  EXPECT_THAT(v->message, HasSubstr("held by 1 arm, but it takes 2"));
  EXPECT_EQ(report.count(ViolationKind::TooFewHolders), 1u);  // one merged violation
}

TEST_F(TwoArmPlanTest, ObjectObjectCollisionAndHoldConflict) {
  sequencing::Plan plan = twoArmPlan(scene_, kTwoArmStep);
  // cube_b put down on top of cube_a in the last frame: an object-object overlap (and cube_b
  // moves unheld, and is not at its goal).
  plan.frames.back().objects[1] = plan.frames.back().objects[0];
  ValidationReport report = validatePlan(scene_, plan);
  expectOnlyKinds(report, {ViolationKind::FinalPose, ViolationKind::ObjectObjectCollision,
                           ViolationKind::UnheldMotion, ViolationKind::FrameDensity});
  EXPECT_THAT(firstOf(report, ViolationKind::ObjectObjectCollision)->bodies,
              ElementsAre("cube_a", "cube_b"));

  // Both arms on the one-arm cube_a at once.
  plan = twoArmPlan(scene_, kTwoArmStep);
  const int k = 5;
  plan.frames[k].holding[0] = test::HeldGrasp{0, 0};
  plan.frames[k].holding[1] = test::HeldGrasp{0, 0};
  report = validatePlan(scene_, plan);
  const Violation* v = firstOf(report, ViolationKind::HoldConflict);
  ASSERT_NE(v, nullptr) << describe(report);
  EXPECT_THAT(v->bodies, ElementsAre("cube_a", "left", "right"));
  EXPECT_THAT(v->message, HasSubstr("2 arms hold it at frame 5, but it takes 1"));
}

TEST_F(TwoArmPlanTest, TwentyThousandFramesValidateAndRoundTrip) {
  // A dense version of the plan: 3 objects, 2 arms, 5 obstacles.
  const sequencing::Plan plan = twoArmPlan(scene_, 0.0105);
  ASSERT_GT(plan.frames.size(), 18000u);
  ASSERT_LT(plan.frames.size(), 25000u);
  const auto start = std::chrono::steady_clock::now();
  const ValidationReport report = validatePlan(scene_, plan);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(report.valid()) << describe(report);
  std::cout << "validated " << plan.frames.size() << " frames (" << report.statesChecked
            << " states) in " << seconds << " s\n";
  RecordProperty("frames", static_cast<int>(plan.frames.size()));
  RecordProperty("milliseconds", static_cast<int>(seconds * 1000));

  // Writing and reading it back is quick too.
  const auto ioStart = std::chrono::steady_clock::now();
  const std::string text = sequencing::planToJson(plan, scene_);
  const sequencing::Plan back = sequencing::parsePlan(text, "mem", scene_);
  const double ioSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - ioStart).count();
  EXPECT_EQ(back.frames.size(), plan.frames.size());
  std::cout << "wrote and read " << text.size() / 1000 << " kB in " << ioSeconds << " s\n";
}

// ---------------------------------------------------------------------------------------------
// The stored plans under tests/data/plans (used by the CLI tests). Set MAMP_WRITE_TEST_PLANS=1 to
// regenerate them from the builder.

TEST(StoredPlans, HaveTheVerdictsTheCliTestsExpect) {
  const Scene scene = test::loadTestScene("plan_one_arm.yaml");
  const std::string valid = test::sourcePath("tests/data/plans/one_arm_valid.json");
  const std::string fence = test::sourcePath("tests/data/plans/one_arm_through_fence.json");
  if (std::getenv("MAMP_WRITE_TEST_PLANS")) {
    sequencing::writePlan(oneArmPlan(scene, 0.2), scene, valid);
    OneArmVariant variant;
    variant.waypoints = {{5.0, 5.0, 0.0}};
    sequencing::writePlan(oneArmPlan(scene, 0.2, variant), scene, fence);
  }
  EXPECT_TRUE(validatePlan(scene, sequencing::readPlan(valid, scene)).valid());
  const ValidationReport report = validatePlan(scene, sequencing::readPlan(fence, scene));
  expectOnlyKinds(report, {ViolationKind::ObjectObstacleCollision});
  EXPECT_EQ(report.total, 1u);
}

}  // namespace
}  // namespace mamp
