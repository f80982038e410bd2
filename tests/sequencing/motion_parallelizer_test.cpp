// Motion parallelization: shorter plans that stay valid. Every plan here goes through the
// validator.
#include "mamp/sequencing/motion_parallelizer.h"

#include <gtest/gtest.h>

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
  const Scene scene = loadScene(test::sourcePath("scenes/" + file));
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
  EXPECT_LE(run.result.makespan, 0.70 * run.result.sequentialMakespan);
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
    EXPECT_EQ(run.result.parallelization->strategy, strategy);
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
  EXPECT_GT(overlaps[0].overlap, 0.5);                              // they do overlap...
  EXPECT_LT(overlaps[0].overlap, overlaps[0].firstDuration - 0.5);  // ...but not entirely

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

}  // namespace
}  // namespace mamp::sequencing
