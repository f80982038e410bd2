// Property tests of the whole planner on generated scenes (mamp generate's generator): whatever
// the scene, every plan written validates, and `mamp plan` never exits 4 (its own plan invalid) or
// 70 (internal error). Not every scene needs a plan: "not found" and "no plan" are allowed.
//
// Each scene is sequenced and arm-planned once, then parallelized with each strategy (backward,
// forward, best), as `mamp plan` would with `parallelizer:` set; every plan goes through the
// plan file's text and back into the validator. A few scenes also go through the mamp program
// itself, to tie the exit codes to the in-process verdicts.
//
// CI runs 100 scenes (2-8 objects, 2-3 arms) in 10 shards. scripts/soak.sh runs the Soak test
// here on many more, bigger scenes (MAMP_SOAK_* variables) and sums the counts it prints.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "mamp/core/scene_generator.h"
#include "mamp/core/scene_writer.h"
#include "mamp/sequencing/motion_parallelizer.h"
#include "mamp/sequencing/pipeline.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "support/test_budget.h"
#include "support/test_paths.h"

namespace mamp::sequencing {
namespace {

constexpr const char* kStrategies[] = {"backward", "forward", "best"};

/// The generator's options for scene `seed` of a size profile: the sizes cycle with the seed.
SceneGeneratorOptions sceneOptions(std::uint64_t seed, int minObjects, int maxObjects, int minArms,
                                   int maxArms) {
  SceneGeneratorOptions o;
  o.seed = seed;
  o.objects = minObjects + static_cast<int>(seed % (maxObjects - minObjects + 1));
  o.arms = minArms + static_cast<int>((seed / 7) % (maxArms - minArms + 1));
  o.obstacles = static_cast<int>(seed % 4);
  o.pockets = static_cast<int>((seed / 3) % 3);
  o.graspPoints = 1 + static_cast<int>((seed / 5) % 2);
  o.reachesOverlap = seed % 11 != 0;  // now and then each arm to itself
  o.feeders = seed % 13 != 0;
  return o;
}

/// Fast planners for many scenes: RRTConnect for objects, pf or RRTConnect for arms by turns,
/// a short time limit (a query that runs out is "not found": allowed).
PipelineConfig planningConfig(std::uint64_t seed, double timeLimit) {
  PipelineConfig config;
  config.planning.objectPlanner = planners::PlannerSpec("RRTConnect");
  config.planning.armPlanner = planners::PlannerSpec(seed % 2 ? "pf" : "RRTConnect");
  config.planning.timeLimit = timeLimit;
  config.planning.seed = static_cast<unsigned>(seed);
  return config;
}

/// OMPL complains when reseeded after its first generator exists, and reseeds all the same.
void reseed(unsigned seed) {
  const auto level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

struct SceneOutcome {
  bool generated = false;
  std::string generatorFailure;
  std::string planned;  // planned | no plan exists | no plan found | check failed | internal error
  std::string failure;  // the stage and reason when not planned
  int plans = 0;        // plans written and validated (one per strategy when planned)
  int invalidPlans = 0;
  int stepsChecked = 0;
  int stepsDiscarded = 0;
  int candidatesDiscarded = 0;
  std::vector<std::string> problems;  // what broke a property, with the strategy
};

SceneOutcome checkScene(const SceneGeneratorOptions& options, double timeLimit,
                        const std::string& keepSceneAs = "") {
  SceneOutcome out;
  const GeneratedScene generated = generateScene(options);
  if (!generated.scene) {
    out.generatorFailure = generated.failure;
    return out;
  }
  out.generated = true;
  const Scene& scene = *generated.scene;
  if (!keepSceneAs.empty()) std::ofstream(keepSceneAs) << sceneToYaml(scene);
  try {
    PipelineConfig config = planningConfig(options.seed, timeLimit);
    config.parallelize = false;
    reseed(config.planning.seed);
    auto geometry = std::make_shared<const SceneGeometry>(
        scene, planners::resolvedClearance(config.planning, scene.workspace));
    ManipulationPipeline pipeline(geometry, config);
    const PipelineResult result = pipeline.run();
    if (result.outcome == PipelineResult::Outcome::CheckFailed) {
      out.planned = "check failed";
      out.problems.push_back("a generated scene failed the preliminary checks");
      return out;
    }
    if (result.outcome == PipelineResult::Outcome::NoPlanExists ||
        result.outcome == PipelineResult::Outcome::NoPlanFound) {
      out.planned = result.outcome == PipelineResult::Outcome::NoPlanExists ? "no plan exists"
                                                                            : "no plan found";
      const Rejection& last = lastStepBehind(result.rejections, result.rejections.back());
      out.failure = std::string(toString(last.stage)) + ": " + last.reason;
      return out;
    }
    out.planned = "planned";
    if (!result.validation.valid())
      out.problems.push_back("sequential: " + formatViolation(result.validation.violations[0]));
    for (const char* strategy : kStrategies) {
      Schedule schedule(scene);
      for (const auto& t : result.transfers) schedule.appendSequentially(t);
      PipelineConfig parallel = config;
      parallel.parallelize = true;
      parallel.parallelizer = strategy;
      ParallelizationReport report;
      const ParallelizedPlan chosen =
          MotionParallelizer(geometry, parallel).parallelize(schedule, result.sequence, report);
      out.stepsChecked += report.stepsChecked;
      out.stepsDiscarded += report.stepsDiscarded;
      out.candidatesDiscarded += report.candidatesDiscarded;
      // The plan as a file would hold it, read back and validated from scratch.
      const Plan reread = parsePlan(planToJson(chosen.plan, scene), "plan.json", scene);
      const ValidationReport verdict = validatePlan(scene, reread);
      ++out.plans;
      if (!chosen.validation.valid() || !verdict.valid()) {
        ++out.invalidPlans;
        out.problems.push_back(
            std::string(strategy) + ": " + verdict.summary() +
            (verdict.violations.empty() ? "" : ": " + formatViolation(verdict.violations[0])));
      }
      if (reread.makespan > result.sequentialMakespan + 1e-9)
        out.problems.push_back(std::string(strategy) + ": longer than the sequential plan");
    }
  } catch (const std::exception& e) {
    out.planned = "internal error";
    out.problems.push_back(std::string("exception: ") + e.what());
  }
  return out;
}

std::string describe(const SceneGeneratorOptions& options) {
  return describeGeneratorOptions(options);
}

// CI: 100 scenes in 10 shards of 10.
class GeneratedScenes : public ::testing::TestWithParam<int> {};

TEST_P(GeneratedScenes, EveryPlanValidates) {
  const int shard = GetParam();
  int planned = 0;
  const int scenes = test::budgeted(10, 2);
  for (int i = 0; i < scenes; ++i) {
    const std::uint64_t seed = 1 + static_cast<std::uint64_t>(shard * 10 + i);
    const SceneGeneratorOptions options = sceneOptions(seed, 2, 8, 2, 3);
    const SceneOutcome outcome = checkScene(options, 0.25);
    ASSERT_TRUE(outcome.generated) << describe(options) << ": " << outcome.generatorFailure;
    for (const auto& problem : outcome.problems)
      ADD_FAILURE() << describe(options) << ": " << problem;
    if (outcome.planned == "planned") {
      ++planned;
      EXPECT_EQ(outcome.plans, 3);
    }
  }
  // Most generated scenes have a plan: the properties are about plans.
  EXPECT_GE(planned, scenes / 2) << "shard " << shard;
}

INSTANTIATE_TEST_SUITE_P(Shards, GeneratedScenes, ::testing::Range(0, 10));

// The same properties through the mamp program: exit codes 0, 1 (no plan exists) or 5 (no plan
// found) only, and the plan it writes passes `mamp validate`.
TEST(GeneratedScenesThroughTheProgram, ExitCodesAreNeverInvalidPlanOrInternalError) {
  const std::string dir = test::temporaryDirectory();
  for (const std::uint64_t seed : {3u, 17u, 42u}) {
    const SceneGeneratorOptions options = sceneOptions(seed, 2, 8, 2, 3);
    const std::string sceneFile = dir + "/scene" + std::to_string(seed) + ".yaml";
    const auto generated = test::runMamp("generate --seed " + std::to_string(seed) + " --objects " +
                                         std::to_string(options.objects) + " --arms " +
                                         std::to_string(options.arms) + " -o " + sceneFile);
    ASSERT_EQ(generated.exitCode, 0) << generated.output;
    for (const char* strategy : kStrategies) {
      const std::string config = dir + "/" + strategy + ".yaml";
      std::ofstream(config) << "object_planner: RRTConnect\narm_planner: RRTConnect\n"
                               "time_limit: 0.25\nparallelizer: "
                            << strategy << "\n";
      const std::string plan = dir + "/plan" + std::to_string(seed) + strategy + ".json";
      const auto planned =
          test::runMamp("plan " + sceneFile + " --config " + config + " -o " + plan);
      EXPECT_TRUE(planned.exitCode == 0 || planned.exitCode == 1 || planned.exitCode == 5)
          << "seed " << seed << " " << strategy << ": exit " << planned.exitCode << "\n"
          << planned.output;
      if (planned.exitCode != 0) continue;
      const auto validated = test::runMamp("validate " + sceneFile + " " + plan + " -q");
      EXPECT_EQ(validated.exitCode, 0) << validated.output;
    }
  }
}

// scripts/soak.sh: MAMP_SOAK_FIRST, MAMP_SOAK_COUNT, MAMP_SOAK_STRIDE (take every STRIDE-th seed,
// for sharding), MAMP_SOAK_OBJECTS (min-max), MAMP_SOAK_ARMS (min-max), MAMP_SOAK_TIME_LIMIT,
// MAMP_SOAK_KEEP (a folder for the scenes that broke a property), MAMP_SOAK_SCENE_OUT (write the
// scene there, for a run through the mamp program). Prints one line per scene; fails when a
// property broke.
std::string underscored(std::string text) {
  for (char& ch : text)
    if (ch == ' ') ch = '_';
  return text;
}

int envInt(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}

std::pair<int, int> envRange(const char* name, int lo, int hi) {
  const char* value = std::getenv(name);
  if (!value) return {lo, hi};
  std::istringstream in(value);
  char dash = 0;
  in >> lo >> dash >> hi;
  return {lo, hi};
}

TEST(Soak, GeneratedScenes) {
  if (!std::getenv("MAMP_SOAK_COUNT")) GTEST_SKIP() << "run by scripts/soak.sh";
  const int first = envInt("MAMP_SOAK_FIRST", 1);
  const int count = envInt("MAMP_SOAK_COUNT", 0);
  const int stride = std::max(1, envInt("MAMP_SOAK_STRIDE", 1));
  const auto [minObjects, maxObjects] = envRange("MAMP_SOAK_OBJECTS", 2, 16);
  const auto [minArms, maxArms] = envRange("MAMP_SOAK_ARMS", 2, 4);
  const char* limit = std::getenv("MAMP_SOAK_TIME_LIMIT");
  const double timeLimit = limit ? std::atof(limit) : 0.5;
  const char* keep = std::getenv("MAMP_SOAK_KEEP");
  const char* sceneOut = std::getenv("MAMP_SOAK_SCENE_OUT");
  for (int i = 0; i < count; i += stride) {
    const auto seed = static_cast<std::uint64_t>(first + i);
    const SceneGeneratorOptions options =
        sceneOptions(seed, minObjects, maxObjects, minArms, maxArms);
    const std::string keepAs =
        sceneOut ? std::string(sceneOut)
                 : (keep ? std::string(keep) + "/scene_" + std::to_string(seed) + ".yaml" : "");
    SceneOutcome o = checkScene(options, timeLimit, keepAs);
    if (!sceneOut && keep && o.problems.empty()) std::remove(keepAs.c_str());
    std::cout << "SOAK seed=" << seed << " objects=" << options.objects << " arms=" << options.arms
              << " generated=" << o.generated
              << " outcome=" << underscored(o.generated ? o.planned : "gave up")
              << " plans=" << o.plans << " invalid=" << o.invalidPlans
              << " steps_checked=" << o.stepsChecked << " steps_discarded=" << o.stepsDiscarded
              << " candidates_discarded=" << o.candidatesDiscarded
              << " problems=" << o.problems.size() << " failure=\""
              << (o.generated ? o.failure : o.generatorFailure) << "\"\n";
    for (const auto& problem : o.problems) {
      std::cout << "SOAK-PROBLEM seed=" << seed << ": " << problem << "\n";
      ADD_FAILURE() << describe(options) << ": " << problem;
    }
    std::cout.flush();
  }
}

}  // namespace
}  // namespace mamp::sequencing
