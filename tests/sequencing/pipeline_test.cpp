// Acceptance tests of the whole manipulation planner on the bundled scenes. Every plan produced
// here goes through the plan validator.
#include "mamp/sequencing/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mamp/core/scene_loader.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "support/test_paths.h"

namespace mamp::sequencing {
namespace {

struct Planned {
  std::shared_ptr<const SceneGeometry> geometry;
  std::unique_ptr<ManipulationPipeline> pipeline;
  PipelineResult result;
};

PipelineConfig configFor(const std::string& planner) {
  PipelineConfig config;
  if (planner != "pf") {
    config.planning.objectPlanner = planners::PlannerSpec(planner);
    config.planning.armPlanner = planners::PlannerSpec(planner);
    config.planning.timeLimit = 1.0;  // sampling planners cannot prove failure: keep it short
  }
  return config;
}

Planned plan(const std::string& sceneFile, const PipelineConfig& config) {
  Planned p;
  const Scene scene = loadScene(test::sourcePath("scenes/" + sceneFile));
  p.geometry = std::make_shared<const SceneGeometry>(
      scene, planners::resolvedClearance(config.planning, scene.workspace));
  p.pipeline = std::make_unique<ManipulationPipeline>(p.geometry, config);
  p.result = p.pipeline->run();
  return p;
}

std::vector<int> indices(const Scene& scene, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) out.push_back(scene.objectIndex(n));
  return out;
}

/// The fastest any joint turns between consecutive frames (rad/s).
double largestJointSpeed(const Plan& plan) {
  double largest = 0.0;
  for (std::size_t k = 0; k + 1 < plan.frames.size(); ++k)
    for (std::size_t a = 0; a < plan.frames[k].arms.size(); ++a)
      for (int j = 0; j < 3; ++j)
        largest = std::max(largest, std::abs(angleDifference(plan.frames[k].arms[a][j],
                                                             plan.frames[k + 1].arms[a][j])) /
                                        (plan.frames[k + 1].t - plan.frames[k].t));
  return largest;
}

/// The plan exists, the validator accepts it (it checks max_joint_speed too), and no joint turns
/// faster than max_joint_speed between frames.
void expectValidPlan(const Planned& p, double maxJointSpeed = PipelineConfig().maxJointSpeed) {
  ASSERT_EQ(p.result.outcome, PipelineResult::Outcome::Planned);
  ASSERT_TRUE(p.result.plan.has_value());
  const Plan& plan = *p.result.plan;
  const ValidationReport report = validatePlan(p.geometry->scene(), plan);
  EXPECT_TRUE(report.valid()) << report.summary() << "\n"
                              << (report.violations.empty()
                                      ? ""
                                      : formatViolation(report.violations.front()));
  EXPECT_GT(plan.frames.size(), 10u);
  EXPECT_EQ(plan.maxJointSpeed, maxJointSpeed);
  const double fastest = largestJointSpeed(plan);
  EXPECT_LE(fastest, maxJointSpeed * (1 + 1e-9)) << "max joint speed " << fastest;
  EXPECT_GT(fastest, 0.9 * maxJointSpeed);  // and the arms do move at about the limit
}

bool hasEvent(const Scene& scene, const Plan& plan, EventType type, const std::string& object,
              const std::vector<std::string>& from, const std::vector<std::string>& to) {
  for (const auto& e : plan.events) {
    if (e.type != type || scene.objects[e.object].name != object) continue;
    std::vector<std::string> f, t;
    for (int a : e.fromArms) f.push_back(scene.arms[a].name);
    for (int a : e.toArms) t.push_back(scene.arms[a].name);
    if ((from.empty() || f == from) && (to.empty() || t == to)) return true;
  }
  return false;
}

/// The arms (from, to) of each event of that type and object, by name.
std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> eventsOf(
    const Scene& scene, const Plan& plan, EventType type, const std::string& object) {
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> out;
  for (const auto& e : plan.events) {
    if (e.type != type || scene.objects[e.object].name != object) continue;
    out.emplace_back();
    for (int a : e.fromArms) out.back().first.push_back(scene.arms[a].name);
    for (int a : e.toArms) out.back().second.push_back(scene.arms[a].name);
  }
  return out;
}

using Arms = std::vector<std::string>;
using ArmsFromTo = std::pair<Arms, Arms>;

class Koga1992 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { pf_ = new Planned(plan("koga1992.yaml", configFor("pf"))); }
  static void TearDownTestSuite() {
    delete pf_;
    pf_ = nullptr;
  }
  static Planned* pf_;
};
Planned* Koga1992::pf_ = nullptr;

TEST_F(Koga1992, FindsThePapersSequence) {
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(*pf_));
  const Scene& scene = pf_->geometry->scene();
  EXPECT_EQ(pf_->result.sequence, indices(scene, {"OBJ_3", "OBJ_1", "OBJ_2"}));
}

TEST_F(Koga1992, RejectsTheOtherFiveSequencesAtSequencing) {
  const Scene& scene = pf_->geometry->scene();
  std::vector<int> order = {0, 1, 2};
  int rejected = 0;
  do {
    const auto verdict = pf_->pipeline->sequencer().classify(order);
    if (order == indices(scene, {"OBJ_3", "OBJ_1", "OBJ_2"})) {
      EXPECT_FALSE(verdict.has_value());
      continue;
    }
    ASSERT_TRUE(verdict.has_value());
    ++rejected;
    // Each is disqualified by an object-only query: an object cannot reach its goal past the
    // objects already placed in the corridor.
    EXPECT_EQ(verdict->stage, Stage::Sequencing)
        << pf_->pipeline->describeStep(verdict->object, verdict->atGoal);
    EXPECT_NE(verdict->reason.find("proved infeasible"), std::string::npos) << verdict->reason;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(rejected, 5);
}

TEST_F(Koga1992, HandsObj3FromArm1ToArm2AndSwapsObj2) {
  ASSERT_TRUE(pf_->result.plan.has_value());
  const Scene& scene = pf_->geometry->scene();
  const Plan& plan = *pf_->result.plan;
  // OBJ_3 has a single grasp point, so two arms cannot hold it at once: ARM_1 puts it down and
  // ARM_2 takes it, one handoff event.
  EXPECT_EQ(eventsOf(scene, plan, EventType::Handoff, "OBJ_3"),
            (std::vector<ArmsFromTo>{{{}, {"ARM_2"}}}));
  EXPECT_TRUE(hasEvent(scene, plan, EventType::Release, "OBJ_3", {"ARM_1"}, {}));
  EXPECT_TRUE(
      hasEvent(scene, plan, EventType::Swap, "OBJ_2", {"ARM_1", "ARM_2"}, {"ARM_1", "ARM_2"}));
  // OBJ_1 is carried by ARM_2 alone, start to goal.
  EXPECT_TRUE(hasEvent(scene, plan, EventType::Grasp, "OBJ_1", {}, {"ARM_2"}));
  EXPECT_FALSE(hasEvent(scene, plan, EventType::Handoff, "OBJ_1", {}, {}));
  const auto& transfers = pf_->result.transfers;
  ASSERT_EQ(transfers.size(), 3u);
  EXPECT_EQ(transfers[0].handoffs, 1);
  EXPECT_EQ(transfers[2].swaps, 1);
}

TEST_F(Koga1992, ReportsQueryCountsWithinTheMemoBound) {
  ASSERT_TRUE(pf_->result.plan.has_value());
  const auto& stats = pf_->result.sequencing;
  EXPECT_GE(stats.objectQueries, 3u);
  EXPECT_LE(stats.objectQueries, 3u * 4u);  // n 2^(n-1)
  EXPECT_GE(stats.sequencesConsidered, 1u);
  EXPECT_LE(stats.sequencesConsidered, 6u);
  EXPECT_EQ(stats.armStageAttempts, 3u);
  EXPECT_LT(pf_->result.makespan, 1e4);
  EXPECT_DOUBLE_EQ(pf_->result.plan->makespan, pf_->result.plan->frames.back().t);
}

TEST_F(Koga1992, KeepsMaxJointSpeedInTheParallelPlan) {
  ASSERT_TRUE(pf_->result.parallelization.has_value());
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(*pf_));
}

TEST(Koga1992WithRrtConnect, StillFindsAValidPlan) {
  const Planned p = plan("koga1992.yaml", configFor("RRTConnect"));
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(p));
  EXPECT_EQ(p.result.sequence, indices(p.geometry->scene(), {"OBJ_3", "OBJ_1", "OBJ_2"}));
}

// The worst listing of a dead-end corridor: 28 orders rejected, each by a proof, before the
// only one that works; the plan relays the boxes and validates.
TEST(DeadEndListedDeepestFirst, RejectsEveryWrongOrderByProofAndPlans) {
  Planned p;
  const PipelineConfig config = configFor("pf");
  const Scene scene = loadScene(test::sourcePath("tests/data/scenes/dead_end_deepest_first.yaml"));
  p.geometry = std::make_shared<const SceneGeometry>(
      scene, planners::resolvedClearance(config.planning, scene.workspace));
  p.pipeline = std::make_unique<ManipulationPipeline>(p.geometry, config);
  p.result = p.pipeline->run();
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(p));
  EXPECT_EQ(p.result.sequence, indices(scene, {"S1", "S2", "S3", "S4", "S5", "S6", "S7", "S8"}));
  EXPECT_EQ(p.result.sequencing.objectQueries, 36u);  // 28 rejected steps and the 8 taken
  EXPECT_EQ(p.result.sequencing.armStageAttempts, 8u);
  const std::vector<Rejection>& rejected = p.pipeline->sequencer().rejections();
  EXPECT_EQ(rejected.size(), 28u);
  for (const Rejection& r : rejected) {
    EXPECT_EQ(r.stage, Stage::Sequencing);
    EXPECT_TRUE(r.proved) << r.reason;
  }
  EXPECT_NO_FATAL_FAILURE(expectValidPlan(p));
}

struct SceneCase {
  std::string scene;
  std::string planner;
};

void PrintTo(const SceneCase& c, std::ostream* os) {
  *os << c.scene << " with " << c.planner;
}

class BundledScene : public ::testing::TestWithParam<SceneCase> {};

TEST_P(BundledScene, PlansAndValidates) {
  const Planned p = plan(GetParam().scene, configFor(GetParam().planner));
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(p));
  ASSERT_TRUE(p.result.parallelization.has_value());  // expectValidPlan bounds the joint speed
  const Scene& scene = p.geometry->scene();
  const Plan& result = *p.result.plan;
  if (GetParam().scene == "handoff.yaml") {  // one grasp point: put down by ARM_1, taken by ARM_2
    EXPECT_EQ(eventsOf(scene, result, EventType::Handoff, "BLOCK"),
              (std::vector<ArmsFromTo>{{{}, {"ARM_2"}}}));
  }
  if (GetParam().scene == "two_arm_carry.yaml") {
    EXPECT_TRUE(hasEvent(scene, result, EventType::Grasp, "BEAM", {}, {"ARM_1", "ARM_2"}));
  }
  if (GetParam().scene == "three_arm_relay.yaml") {
    EXPECT_EQ(eventsOf(scene, result, EventType::Handoff, "BLOCK"),
              (std::vector<ArmsFromTo>{{{}, {"ARM_2"}}, {{}, {"ARM_3"}}}));
  }
  if (GetParam().scene == "forced_order.yaml") {  // the deeper goal first, though listed second
    EXPECT_EQ(p.result.sequence, indices(scene, {"SECOND", "FIRST"}));
  }
}

std::vector<SceneCase> bundledCases() {
  std::vector<SceneCase> cases;
  for (const char* scene :
       {"one_arm.yaml", "handoff.yaml", "two_arm_carry.yaml", "three_arm_relay.yaml",
        "forced_order.yaml", "parallel_arms.yaml", "shared_middle.yaml"})
    for (const char* planner : {"pf", "RRTConnect"}) cases.push_back({scene, planner});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Scenes, BundledScene, ::testing::ValuesIn(bundledCases()),
                         [](const ::testing::TestParamInfo<SceneCase>& tested) {
                           std::string name =
                               tested.param.scene.substr(0, tested.param.scene.find('.')) + "_" +
                               tested.param.planner;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(NoSolutionScene, ReportsWhyNoPlanExists) {
  const Planned p = plan("no_solution.yaml", configFor("pf"));
  EXPECT_EQ(p.result.outcome, PipelineResult::Outcome::NoPlanExists);
  EXPECT_FALSE(p.result.plan.has_value());
  ASSERT_EQ(p.result.rejections.size(), 1u);
  const Rejection& r = p.result.rejections.front();
  EXPECT_EQ(r.stage, Stage::Sequencing);
  EXPECT_EQ(r.object, 0);
  EXPECT_TRUE(r.proved);
  EXPECT_NE(r.reason.find("proved infeasible"), std::string::npos) << r.reason;
}

TEST(NoSolutionScene, APlannerThatCannotProveFindsNoPlanButDoesNotClaimNoneExists) {
  PipelineConfig config = configFor("RRTConnect");
  config.planning.timeLimit = 0.2;
  const Planned p = plan("no_solution.yaml", config);
  EXPECT_EQ(p.result.outcome, PipelineResult::Outcome::NoPlanFound);
  ASSERT_EQ(p.result.rejections.size(), 1u);
  EXPECT_FALSE(p.result.rejections.front().proved);
}

TEST(Determinism, SameSceneAndConfigGiveTheSamePlan) {
  const Planned a = plan("handoff.yaml", configFor("pf"));
  const Planned b = plan("handoff.yaml", configFor("pf"));
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(a));
  ASSERT_NO_FATAL_FAILURE(expectValidPlan(b));
  // The whole file, stats included, byte for byte: no wall-clock time in it.
  const Scene& scene = a.geometry->scene();
  const std::string textA = planToJson(*a.result.plan, scene);
  const std::string textB = planToJson(*b.result.plan, scene);
  EXPECT_EQ(textA, textB);
  EXPECT_EQ(textA.find("\"seconds\""), std::string::npos);
  EXPECT_GT(a.result.times.total, 0.0);  // the times are still measured, outside the plan
}

TEST(JointSpeed, ParallelPlansKeepAnyMaxJointSpeed) {
  // Every carry is timed by the peak joint rate along its inverse-kinematics path, whatever the
  // speed; parallel_arms overshot the most (1.0105 rad/s against 1.0) when carries were timed by
  // their joint chords.
  for (const double speed : {0.5, 2.0}) {
    PipelineConfig config = configFor("pf");
    config.maxJointSpeed = speed;
    const Planned p = plan("parallel_arms.yaml", config);
    ASSERT_NO_FATAL_FAILURE(expectValidPlan(p, speed)) << speed;
    ASSERT_TRUE(p.result.parallelization.has_value());
  }
}

}  // namespace
}  // namespace mamp::sequencing
