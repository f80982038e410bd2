// Motion parallelization: shorter plans that stay valid. Every plan here goes through the
// validator.
#include "mamp/sequencing/motion_parallelizer.h"

#include <algorithm>
#include <tuple>

#include <gtest/gtest.h>

#include "mamp/core/scene_generator.h"
#include "mamp/core/scene_loader.h"
#include "mamp/sequencing/pipeline.h"
#include "mamp/sequencing/plan_validator.h"
#include "support/test_paths.h"

namespace mamp::sequencing {
namespace {

struct PlannedRun {
  std::shared_ptr<const SceneGeometry> geometry;
  PipelineResult result;
};

PlannedRun planScene(const std::string& file, const std::string& parallelizer = "best",
                     bool parallelize = true) {
  PipelineConfig config;
  config.parallelize = parallelize;
  config.parallelizer = parallelizer;
  const std::string path = file.find('/') == std::string::npos ? "scenes/" + file : file;
  const Scene scene = loadScene(test::sourcePath(path));
  PlannedRun run;
  run.geometry = std::make_shared<const SceneGeometry>(
      scene, planners::resolvedClearance(config.planning, scene.workspace));
  run.result = ManipulationPipeline(run.geometry, config).run();
  return run;
}

void expectValid(const PlannedRun& run) {
  ASSERT_EQ(run.result.outcome, PipelineResult::Outcome::Planned);
  const auto report = validatePlan(run.geometry->scene(), *run.result.plan);
  EXPECT_TRUE(report.valid()) << report.summary() << "\n"
                              << (report.violations.empty()
                                      ? ""
                                      : formatViolation(report.violations.front()));
}

double duration(const ObjectTransfer& transfer) {
  double total = 0.0;
  for (const auto& item : transfer.items)
    if (item.motion) total += item.motion->duration();
  return total;
}

TEST(MotionParallelizer, Koga1992BeatsTheSequentialPlanByThePapersTarget) {
  const PlannedRun run = planScene("koga1992.yaml");
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  ASSERT_TRUE(run.result.parallelization.has_value());
  const auto& report = *run.result.parallelization;
  EXPECT_LT(run.result.makespan, run.result.sequentialMakespan);
  EXPECT_LE(run.result.makespan, 0.62 * run.result.sequentialMakespan);  // issue 11 (was 0.665)
  EXPECT_DOUBLE_EQ(report.parallelMakespan, run.result.makespan);
  EXPECT_DOUBLE_EQ(report.sequentialMakespan, run.result.sequentialMakespan);
  EXPECT_GE(report.mergedReturns, 1);  // ARM_2 goes from OBJ_3's goal straight to OBJ_1
  EXPECT_GE(report.waits, 1);          // ARM_1 waits at OBJ_2 instead of going home
  EXPECT_FALSE(report.overlaps.empty());
}

TEST(MotionParallelizer, BothOverlapStrategiesGiveValidShorterPlans) {
  for (const char* strategy : {"backward", "forward"}) {
    const PlannedRun run = planScene("koga1992.yaml", strategy);
    ASSERT_NO_FATAL_FAILURE(expectValid(run)) << strategy;
    // "forward" may keep its variant "forward, arms moved early"; never a fallback.
    EXPECT_EQ(run.result.parallelization->strategy.rfind(strategy, 0), 0u)
        << run.result.parallelization->strategy;
    EXPECT_LT(run.result.makespan, run.result.sequentialMakespan) << strategy;
  }
}

TEST(MotionParallelizer, ArmsThatNeverMeetRunSideBySide) {
  const PlannedRun run = planScene("parallel_arms.yaml");
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  ASSERT_EQ(run.result.transfers.size(), 2u);
  const double longer =
      std::max(duration(run.result.transfers[0]), duration(run.result.transfers[1]));
  const double shorter =
      std::min(duration(run.result.transfers[0]), duration(run.result.transfers[1]));
  EXPECT_LE(run.result.makespan, 1.02 * longer);
  EXPECT_GE(run.result.makespan, longer - 1e-9);
  EXPECT_NEAR(run.result.sequentialMakespan, longer + shorter, 1e-6);
}

TEST(MotionParallelizer, StopsTheOverlapBeforeTheArmsWouldCollide) {
  const PlannedRun run = planScene("shared_middle.yaml", "backward");
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  const auto& overlaps = run.result.parallelization->overlaps;
  ASSERT_EQ(overlaps.size(), 1u);
  EXPECT_GT(overlaps[0].overlap, 0.5);                               // they do overlap...
  EXPECT_LT(overlaps[0].overlap, overlaps[0].firstDuration - 1e-6);  // ...but not entirely

  // Starting the second path together with the first makes the arms collide over the middle.
  PipelineConfig config;
  const Scene& scene = run.geometry->scene();
  Schedule together(scene);
  for (const auto& t : run.result.transfers) together.appendSequentially(t);
  auto& motions = together.motions();
  std::size_t second = 0;
  while (second < motions.size() && motions[second].motion.arms == motions.front().motion.arms)
    ++second;
  ASSERT_LT(second, motions.size());
  const double shift = motions[second].start;
  for (std::size_t i = second; i < motions.size(); ++i) motions[i].start -= shift;
  const MotionParallelizer parallelizer(run.geometry, config);
  EXPECT_TRUE(MotionParallelizer::respectsOrder(together));
  EXPECT_FALSE(parallelizer.collisionFree(together, 0.0, together.makespan()));
}

TEST(MotionParallelizer, AnArmMovingTwoObjectsInARowDoesNotGoBackToRest) {
  const PlannedRun run = planScene("forced_order.yaml");
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  EXPECT_GE(run.result.parallelization->mergedReturns, 1);
  const Scene& scene = run.geometry->scene();
  const Plan& plan = *run.result.plan;
  // Between letting go of the first object and taking the second, the arm is never at rest.
  double released = -1, grasped = -1;
  for (const auto& e : plan.events) {
    if (e.type == EventType::Release && released < 0) released = e.t;
    if (e.type == EventType::Grasp && released >= 0 && grasped < 0) grasped = e.t;
  }
  ASSERT_GT(grasped, released);
  const ArmConfig& rest = scene.arms[0].rest;
  for (const auto& f : plan.frames) {
    if (f.t <= released || f.t >= grasped) continue;
    double away = 0.0;
    for (int j = 0; j < 3; ++j)
      away = std::max(away, std::abs(angleDifference(f.arms[0][j], rest[j])));
    EXPECT_GT(away, 0.05) << "at rest at t=" << f.t;
  }
}

TEST(MotionParallelizer, NoParallelizationKeepsTheSequentialPlan) {
  const PlannedRun run = planScene("handoff.yaml", "best", /*parallelize=*/false);
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  EXPECT_FALSE(run.result.parallelization.has_value());
  EXPECT_DOUBLE_EQ(run.result.makespan, run.result.sequentialMakespan);
}

// Issue 11: eight boxes relayed from ARM_1 to ARM_2 into a dead end. The backward overlap let
// ARM_1 take its next box before its handoff of the previous one was over, and the plan failed its
// own validation (mamp plan exited 4 at 357aa08 with backward and best, on both variants).
class RelayIntoADeadEnd : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(RelayIntoADeadEnd, GivesAValidParallelPlan) {
  const auto& [scene, strategy] = GetParam();
  const PlannedRun run = planScene(scene, strategy);
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  ASSERT_EQ(run.result.sequence.size(), 8u);
  const auto& report = *run.result.parallelization;
  EXPECT_LT(run.result.makespan, 0.75 * run.result.sequentialMakespan) << report.strategy;
  // The validated plan is the one offered: nothing had to be thrown away whole.
  EXPECT_EQ(report.candidatesDiscarded, 0);
  EXPECT_TRUE(run.result.validation.valid());
  int handoffs = 0;
  for (const auto& t : run.result.transfers) handoffs += t.handoffs;
  EXPECT_GE(handoffs, 6);
}

INSTANTIATE_TEST_SUITE_P(
    Strategies, RelayIntoADeadEnd,
    ::testing::Combine(::testing::Values("relay_dead_end.yaml",
                                         "tests/data/scenes/relay_dead_end_one_grasp.yaml"),
                       ::testing::Values("backward", "forward", "best")),
    [](const auto& tested) {
      const std::string scene = std::get<0>(tested.param);
      return std::string(scene.find("one_grasp") != std::string::npos ? "OneGrasp" : "TwoGrasps") +
             "_" + std::get<1>(tested.param);
    });

/// The arms holding `object` in a frame.
std::vector<int> holders(const PlanFrame& frame, int object) {
  std::vector<int> out;
  for (std::size_t a = 0; a < frame.holding.size(); ++a)
    if (frame.holding[a] && frame.holding[a]->object == object) out.push_back(static_cast<int>(a));
  return out;
}

TEST(Handoff, TheReceiverComesWhileTheGiverHoldsAndBothHoldAtTheHandoff) {
  const PlannedRun run = planScene("relay_dead_end.yaml");
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  const Plan& plan = *run.result.plan;
  const Scene& scene = run.geometry->scene();
  int inAir = 0;
  for (const auto& e : plan.events) {
    if (e.type != EventType::Handoff) continue;
    // One event: ARM_1 gives, ARM_2 takes; no release of the object by ARM_1 before it.
    ASSERT_EQ(e.fromArms, std::vector<int>{0});
    ASSERT_EQ(e.toArms, std::vector<int>{1});
    for (const auto& r : plan.events) {
      if (r.object == e.object && r.type == EventType::Release) {
        EXPECT_NE(r.fromArms, std::vector<int>{0}) << scene.objects[e.object].name;
      }
    }
    // At the handoff's frame both arms hold the box; before it ARM_1 alone, after it ARM_2 alone.
    std::size_t k = 0;
    while (k < plan.frames.size() && plan.frames[k].t < e.t - 1e-9) ++k;
    ASSERT_LT(k + 1, plan.frames.size());
    ASSERT_NEAR(plan.frames[k].t, e.t, 1e-9);
    EXPECT_EQ(holders(plan.frames[k], e.object), (std::vector<int>{0, 1}));
    EXPECT_EQ(holders(plan.frames[k - 1], e.object), std::vector<int>{0});
    EXPECT_EQ(holders(plan.frames[k + 1], e.object), std::vector<int>{1});
    // ARM_2 was on its way while ARM_1 still held the box.
    bool approachedWhileHeld = false;
    for (std::size_t j = 1; j < k; ++j)
      approachedWhileHeld |= holders(plan.frames[j], e.object) == std::vector<int>{0} &&
                             plan.frames[j].arms[1] != plan.frames[j - 1].arms[1];
    EXPECT_TRUE(approachedWhileHeld) << scene.objects[e.object].name;
    ++inAir;
  }
  EXPECT_GE(inAir, 6);
}

/// The sequential schedule of a scene, as the pipeline hands it to the parallelizer.
Schedule sequentialSchedule(const PlannedRun& run) {
  Schedule schedule(run.geometry->scene());
  for (const auto& t : run.result.transfers) schedule.appendSequentially(t);
  return schedule;
}

TEST(Handoff, EndsOnlyWhenTheReceiverHolds) {
  const PlannedRun run = planScene("relay_dead_end.yaml", "best", /*parallelize=*/false);
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  const Schedule sequential = sequentialSchedule(run);
  ASSERT_TRUE(MotionParallelizer::respectsOrder(sequential));
  // The first handoff: it rides on the end of ARM_2's approach; then ARM_1 goes back, then ARM_2
  // carries the box on.
  const auto& events = sequential.events();
  const auto handoff = std::find_if(events.begin(), events.end(), [](const ScheduledEvent& e) {
    return e.event.type == EventType::Handoff;
  });
  ASSERT_NE(handoff, events.end());
  ASSERT_TRUE(handoff->atEnd);
  const auto& motions = sequential.motions();
  std::size_t approach = 0;
  while (motions[approach].id != handoff->motionId) ++approach;
  ASSERT_LT(approach + 2, motions.size());
  const double t = sequential.eventTime(*handoff);
  ASSERT_EQ(motions[approach + 1].motion.arms, std::vector<int>{0});  // ARM_1 goes back
  ASSERT_EQ(motions[approach + 2].motion.kind, Motion::Kind::Carry);  // ARM_2 carries on

  // ARM_1 leaving before ARM_2 holds the box: the giver would still be holding it.
  Schedule early = sequential;
  early.motions()[approach + 1].start = t - 0.5;
  EXPECT_FALSE(MotionParallelizer::respectsOrder(early));
  // ARM_2 arriving before ARM_1's carry has brought the box: no.
  Schedule arrivesFirst = sequential;
  arrivesFirst.motions()[approach].start -=
      0.5 * motions[approach - 1].motion.duration() + motions[approach].motion.duration();
  EXPECT_FALSE(MotionParallelizer::respectsOrder(arrivesFirst));
  // ARM_2 carrying off at the very instant of the handoff: the frame at the handoff would see the
  // box move while its holders change.
  Schedule atOnce = sequential;
  for (std::size_t i = approach + 2; i < atOnce.motions().size(); ++i)
    atOnce.motions()[i].start -= motions[approach + 2].start - t;
  EXPECT_FALSE(MotionParallelizer::respectsOrder(atOnce));
  // A moment later is fine as far as order goes (ARM_1 going back meanwhile).
  Schedule later = atOnce;
  for (std::size_t i = approach + 2; i < later.motions().size(); ++i)
    later.motions()[i].start += 1e-3;
  later.motions()[approach + 1].start = t;
  EXPECT_TRUE(MotionParallelizer::respectsOrder(later));
}

// Whatever the search's own simulation says, the plan returned is valid: with a simulation that
// accepts every probe, the arms of shared_middle would run into each other, and the validator
// alone has to throw those steps out.
TEST(Parallelization, TheValidatorAloneKeepsThePlanValid) {
  const PlannedRun run = planScene("shared_middle.yaml", "best", /*parallelize=*/false);
  ASSERT_NO_FATAL_FAILURE(expectValid(run));
  PipelineConfig config;
  MotionParallelizer parallelizer(run.geometry, config);
  parallelizer.setProbeCheck([](const Schedule&, double, double) { return true; });
  ParallelizationReport report;
  const ParallelizedPlan chosen =
      parallelizer.parallelize(sequentialSchedule(run), run.result.sequence, report);
  const Scene& scene = run.geometry->scene();
  const ValidationReport verdict = validatePlan(scene, chosen.plan);
  EXPECT_TRUE(verdict.valid()) << verdict.summary();
  EXPECT_TRUE(chosen.validation.valid());
  // The candidates made blindly failed whole, were counted with their first violation, and were
  // made again with each step checked; the steps the validator rejected were counted too.
  EXPECT_GE(report.candidatesDiscarded, 1);
  bool namedAViolation = false;
  for (const auto& c : report.candidates)
    namedAViolation |=
        c.validated && !c.valid && c.firstViolation.find("collision") != std::string::npos;
  EXPECT_TRUE(namedAViolation);
  EXPECT_GE(report.stepsDiscarded, 1);
  EXPECT_NE(report.firstDiscarded.find(" collision "), std::string::npos) << report.firstDiscarded;
  EXPECT_NE(report.strategy.find("steps checked"), std::string::npos) << report.strategy;
  // And it is still a parallel plan, shorter than the sequential one.
  EXPECT_LT(chosen.plan.makespan, run.result.sequentialMakespan - 1.0);
}

// The first round of candidates is made on several threads: whatever their number, the plan, the
// candidates and every count are those of one thread. On bundled and generated scenes.
TEST(Parallelization, TheThreadCountChangesNothingButTheTime) {
  std::vector<std::shared_ptr<const SceneGeometry>> scenes;
  for (const char* file : {"koga1992.yaml", "shared_middle.yaml", "handoff.yaml"})
    scenes.push_back(planScene(file, "best", false).geometry);
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    SceneGeneratorOptions options;
    options.seed = seed;
    options.objects = 3;
    options.arms = 2 + static_cast<int>(seed % 2);
    const GeneratedScene generated = generateScene(options);
    if (generated.scene) scenes.push_back(std::make_shared<const SceneGeometry>(*generated.scene));
  }
  ASSERT_GE(scenes.size(), 5u);
  int compared = 0;
  for (const auto& geometry : scenes) {
    PipelineConfig config;
    config.parallelize = false;
    // The direct transits the parallelizer plans must not run out of time in one of the runs and
    // not in another (a loaded or sanitized machine): a limit they never reach.
    config.planning.timeLimit = 600.0;
    const PipelineResult sequential = ManipulationPipeline(geometry, config).run();
    if (sequential.outcome != PipelineResult::Outcome::Planned) continue;
    Schedule schedule(geometry->scene());
    for (const auto& t : sequential.transfers) schedule.appendSequentially(t);
    std::vector<ParallelizationReport> reports;
    std::vector<ParallelizedPlan> plans;
    for (int threads : {1, 2, 5}) {
      config.parallelizerThreads = threads;
      ParallelizationReport report;
      plans.push_back(
          MotionParallelizer(geometry, config).parallelize(schedule, sequential.sequence, report));
      reports.push_back(report);
    }
    const std::string& name = geometry->scene().name;
    for (std::size_t k = 1; k < plans.size(); ++k) {
      EXPECT_TRUE(plans[k].validation.valid()) << name;
      EXPECT_EQ(plans[k].plan.makespan, plans[0].plan.makespan) << name;
      ASSERT_EQ(plans[k].plan.frames.size(), plans[0].plan.frames.size()) << name;
      for (std::size_t f = 0; f < plans[0].plan.frames.size(); ++f) {
        EXPECT_EQ(plans[k].plan.frames[f].arms, plans[0].plan.frames[f].arms) << name;
        const auto& a = plans[k].plan.frames[f].objects;
        const auto& b = plans[0].plan.frames[f].objects;
        for (std::size_t o = 0; o < a.size(); ++o)
          EXPECT_TRUE(a[o].x == b[o].x && a[o].y == b[o].y && a[o].theta == b[o].theta) << name;
      }
      const ParallelizationReport &a = reports[k], &b = reports[0];
      EXPECT_EQ(a.strategy, b.strategy) << name;
      EXPECT_EQ(a.sequentialMakespan, b.sequentialMakespan) << name;
      EXPECT_EQ(a.parallelMakespan, b.parallelMakespan) << name;
      EXPECT_EQ(a.mergedReturns, b.mergedReturns) << name;
      EXPECT_EQ(a.waits, b.waits) << name;
      EXPECT_EQ(a.simulations, b.simulations) << name;
      EXPECT_EQ(a.stepsChecked, b.stepsChecked) << name;
      EXPECT_EQ(a.stepsDiscarded, b.stepsDiscarded) << name;
      EXPECT_EQ(a.candidatesDiscarded, b.candidatesDiscarded) << name;
      EXPECT_EQ(a.firstDiscarded, b.firstDiscarded) << name;
      ASSERT_EQ(a.overlaps.size(), b.overlaps.size()) << name;
      for (std::size_t o = 0; o < b.overlaps.size(); ++o) {
        EXPECT_EQ(a.overlaps[o].first, b.overlaps[o].first) << name;
        EXPECT_EQ(a.overlaps[o].second, b.overlaps[o].second) << name;
        EXPECT_EQ(a.overlaps[o].firstDuration, b.overlaps[o].firstDuration) << name;
        EXPECT_EQ(a.overlaps[o].overlap, b.overlaps[o].overlap) << name;
      }
      ASSERT_EQ(a.candidates.size(), b.candidates.size()) << name;
      for (std::size_t c = 0; c < b.candidates.size(); ++c) {
        EXPECT_EQ(a.candidates[c].strategy, b.candidates[c].strategy) << name;
        EXPECT_EQ(a.candidates[c].makespan, b.candidates[c].makespan) << name;
        EXPECT_EQ(a.candidates[c].validated, b.candidates[c].validated) << name;
        EXPECT_EQ(a.candidates[c].valid, b.candidates[c].valid) << name;
        EXPECT_EQ(a.candidates[c].firstViolation, b.candidates[c].firstViolation) << name;
      }
    }
    ++compared;
  }
  EXPECT_GE(compared, 4);
}

}  // namespace
}  // namespace mamp::sequencing
