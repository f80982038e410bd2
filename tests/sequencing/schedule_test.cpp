// Carry timing and the schedule: an arm carrying an object follows inverse kinematics of the
// interpolated object pose, not the joint chord between waypoints, so timing a carry by its chords
// lets joints turn faster than max_joint_speed between waypoints. timeMotion(scene, ...) bounds the
// peak rate instead; the schedule's plan frames then keep the speed, and the plans validate.
#include "mamp/sequencing/schedule.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "mamp/sequencing/manipulation_path.h"
#include "mamp/sequencing/plan_validator.h"
#include "sequencing/plan_builder.h"

namespace mamp::sequencing {
namespace {

/// The puck of plan_one_arm.yaml carried from its initial pose to its goal (turning it by 0.5
/// rad) in `waypoints` intervals, far apart so that the arm's joint path bends between them.
Motion coarseCarry(const Scene& scene, int waypoints) {
  Motion motion;
  motion.kind = Motion::Kind::Carry;
  motion.object = 0;
  motion.arms = {0};
  motion.grasp.holds = {ArmHold{0, 0, ElbowBranch::Positive}};
  const Pose2 from = scene.objects[0].initial;
  const Pose2 to = *scene.objects[0].goal;
  for (int i = 0; i <= waypoints; ++i) {
    const Pose2 pose = interpolate(from, to, static_cast<double>(i) / waypoints);
    const auto q = holdConfiguration(scene, 0, pose, motion.grasp.holds[0]);
    EXPECT_TRUE(q.has_value());
    motion.objectPoses.push_back(pose);
    motion.configs.push_back({*q});
  }
  return motion;
}

/// The fastest any joint turns between states of the timed carry sampled `perInterval` times per
/// waypoint interval, as carryConfigsAt (and so the schedule) plays it.
double peakJointSpeed(const Scene& scene, const Motion& motion, int perInterval) {
  double peak = 0.0;
  for (std::size_t w = 0; w + 1 < motion.configs.size(); ++w) {
    const double span = motion.times[w + 1] - motion.times[w];
    std::vector<ArmConfig> previous = motion.configs[w];
    for (int i = 1; i <= perInterval; ++i) {
      const std::vector<ArmConfig> next =
          carryConfigsAt(scene, motion, w, static_cast<double>(i) / perInterval);
      for (int j = 0; j < 3; ++j)
        peak = std::max(
            peak, std::abs(angleDifference(previous[0][j], next[0][j])) / (span / perInterval));
      previous = next;
    }
  }
  return peak;
}

TEST(CarryTiming, ChordTimingOvershootsBetweenWaypointsAndTheIkBoundDoesNot) {
  const Scene scene = test::loadTestScene("plan_one_arm.yaml");
  for (const int waypoints : {2, 5, 40}) {
    Motion chord = coarseCarry(scene, waypoints);
    timeMotion(chord, 1.0);  // the chord timing: exactly 1 rad/s from waypoint to waypoint
    Motion bounded = chord;
    timeMotion(scene, bounded, 1.0);
    const double chordPeak = peakJointSpeed(scene, chord, 400);
    const double boundedPeak = peakJointSpeed(scene, bounded, 400);
    // The cause of the overshoot: between waypoints the joints follow IK, not the chord.
    EXPECT_GT(chordPeak, 1.0 + 1e-6) << waypoints << " waypoint intervals";
    EXPECT_LE(boundedPeak, 1.0 + 1e-9) << waypoints << " waypoint intervals";
    // And the bound costs little time: the peak stays close to the limit.
    EXPECT_GT(boundedPeak, 0.9) << waypoints;
    EXPECT_GE(bounded.duration(), chord.duration());
    EXPECT_LT(bounded.duration(), 1.2 * chord.duration()) << waypoints;
  }
}

TEST(CarryTiming, TheScheduleFramesOfAScheduledCarryKeepTheSpeedAndValidate) {
  const Scene scene = test::loadTestScene("plan_one_arm.yaml");
  const double maxJointSpeed = 0.7;
  ObjectTransfer transfer;
  transfer.object = 0;
  const Motion carry = coarseCarry(scene, 40);
  // Approach from rest, grasp, carry, release, back to rest.
  Motion approach;
  approach.arms = {0};
  approach.configs = {{scene.arms[0].rest}, carry.configs.front()};
  timeMotion(scene, approach, maxJointSpeed);
  Motion timedCarry = carry;
  timeMotion(scene, timedCarry, maxJointSpeed);
  Motion back;
  back.arms = {0};
  back.configs = {carry.configs.back(), {scene.arms[0].rest}};
  timeMotion(scene, back, maxJointSpeed);
  GraspEvent grasp;
  grasp.type = EventType::Grasp;
  grasp.object = 0;
  grasp.toArms = {0};
  grasp.holdsTaken = {{0, HeldGrasp{0, 0}}};
  GraspEvent release;
  release.type = EventType::Release;
  release.endsMotion = true;
  release.object = 0;
  release.fromArms = {0};
  transfer.items = {{approach, std::nullopt},
                    {std::nullopt, grasp},
                    {timedCarry, std::nullopt},
                    {std::nullopt, release},
                    {back, std::nullopt}};
  Schedule schedule(scene);
  schedule.appendSequentially(transfer);

  Plan plan;
  plan.scene = scene.name;
  plan.sequence = {0};
  plan.maxStep = 0.01;  // much finer than the waypoints: many frames fall between them
  plan.maxJointSpeed = maxJointSpeed;
  plan.frames = sampleFrames(scene, schedule, plan.maxStep);
  plan.events = schedule.planEvents();
  plan.makespan = plan.frames.back().t;
  ASSERT_GT(plan.frames.size(), 10 * carry.configs.size());
  const ValidationReport report = validatePlan(scene, plan);
  EXPECT_TRUE(report.valid()) << report.summary() << "\n"
                              << (report.violations.empty()
                                      ? ""
                                      : formatViolation(report.violations.front()));

  // Timed by the chords instead, the same schedule breaks the speed limit, and the validator
  // says so.
  Schedule chordSchedule(scene);
  Motion chordCarry = carry;
  timeMotion(chordCarry, maxJointSpeed);
  transfer.items[2].motion = chordCarry;
  chordSchedule.appendSequentially(transfer);
  Plan chordPlan = plan;
  chordPlan.frames = sampleFrames(scene, chordSchedule, plan.maxStep);
  chordPlan.events = chordSchedule.planEvents();
  chordPlan.makespan = chordPlan.frames.back().t;
  const ValidationReport chordReport = validatePlan(scene, chordPlan);
  EXPECT_EQ(chordReport.kinds(), std::vector<ViolationKind>{ViolationKind::JointSpeed})
      << chordReport.summary();
}

}  // namespace
}  // namespace mamp::sequencing
