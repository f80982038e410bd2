#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <optional>
#include "mamp/bench/suite_runner.h"

#include "mamp/core/scene_generator.h"
#include "mamp/core/scene_loader.h"
#include "mamp/planners/cspace/cspace_cache.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/sequencing/pipeline.h"
#include "mamp/sequencing/plan_validator.h"
#include "progress_bar.h"

namespace mamp::bench {

namespace {

using namespace mamp::sequencing;

/// Reseeds OMPL between runs of one process. OMPL complains (as an error) when seeding after its
/// first generator exists, yet reseeds all the same: the complaint is silenced.
void reseed(unsigned seed) {
  const auto level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

std::string outcomeName(PipelineResult::Outcome outcome) {
  switch (outcome) {
    case PipelineResult::Outcome::Planned:
      return "planned";
    case PipelineResult::Outcome::NoPlanExists:
      return "no plan exists";
    case PipelineResult::Outcome::NoPlanFound:
      return "no plan found";
    default:
      return "check failed";
  }
}

/// A scene of the suite: a file, or one drawn by the generator.
struct SceneSource {
  std::string file;
  std::optional<SceneGeneratorOptions> generated;
};

std::vector<SceneSource> sceneSources(const Suite& suite) {
  std::vector<SceneSource> sources;
  for (const auto& file : suite.scenes) sources.push_back({resolvePath(suite, file), {}});
  if (const auto& g = suite.generated) {
    for (int objects : g->objects)
      for (int arms : g->arms)
        for (int k = 0; k < g->scenes; ++k) {
          SceneGeneratorOptions o;
          // One seed per size and index, the same whatever else the suite lists.
          o.seed = static_cast<std::uint64_t>(g->seed) * 1000003u +
                   static_cast<std::uint64_t>(objects * 100 + arms * 10 + k);
          o.objects = objects;
          o.arms = arms;
          o.obstacles = g->obstacles;
          o.pockets = g->pockets;
          o.graspPoints = g->graspPoints;
          sources.push_back({"", o});
        }
  }
  return sources;
}

}  // namespace

nlohmann::json runPipelineSuite(const Suite& suite, const RunOptions& options) {
  const int runs = options.runs.value_or(suite.runs);
  const std::vector<SceneSource> sources = sceneSources(suite);
  struct Item {
    std::size_t scene, setup;
    int run;
  };
  std::vector<Item> items;
  for (std::size_t s = 0; s < sources.size(); ++s)
    for (std::size_t c = 0; c < suite.setups.size(); ++c)
      for (int r = 0; r < runs; ++r) items.push_back({s, c, r});
  std::vector<Item> mine;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (static_cast<int>(i % options.shardCount) == options.shardIndex) mine.push_back(items[i]);

  ProgressBar progress(mine.size(), options.progress);
  nlohmann::json records = nlohmann::json::array();
  for (const Item& item : mine) {
    const SceneSource& source = sources[item.scene];
    const PipelineSetup& setup = suite.setups[item.setup];
    nlohmann::json record = {{"config", setup.label}, {"run", item.run}};
    Scene scene;
    if (source.generated) {
      const GeneratedScene generated = generateScene(*source.generated);
      record["generator"] = describeGeneratorOptions(*source.generated);
      record["objects"] = source.generated->objects;
      record["arms"] = source.generated->arms;
      // The sequencer's bound on object queries: n 2^(n-1).
      record["object_query_bound"] = static_cast<double>(source.generated->objects) *
                                     std::ldexp(1.0, source.generated->objects - 1);
      if (!generated.scene) {
        record["scene"] = "generated_" + std::to_string(source.generated->seed);
        record["outcome"] = "generator gave up: " + generated.failure;
        record["valid"] = false;
        record["success"] = false;
        records.push_back(record);
        progress.step(record["scene"].get<std::string>() + " " + setup.label);
        continue;
      }
      scene = *generated.scene;
    } else {
      scene = loadScene(source.file);
    }
    PipelineConfig config;
    readPipelineConfig(YamlReader(scene.planning.sourceFile), scene.planning.node, config);
    const YamlReader reader(resolvePath(suite, setup.configFile));
    readPipelineConfig(reader, reader.parseFile(), config);
    if (suite.timeLimitGiven) config.planning.timeLimit = suite.timeLimit;
    if (options.timeLimit) config.planning.timeLimit = *options.timeLimit;
    if (suite.searchTimeLimit) config.searchTimeLimit = *suite.searchTimeLimit;
    config.planning.seed = suite.seed + static_cast<unsigned>(item.run);
    reseed(config.planning.seed);
    planners::validatePlanningConfig(config.planning, scene.workspace);

    auto geometry = std::make_shared<const SceneGeometry>(
        scene, planners::resolvedClearance(config.planning, scene.workspace));
    // Every run starts cold; within it, pf's queries share C-space layers (docs/benchmarks.md).
    const auto& cache = planners::CSpaceCache::shared();
    cache->clear();
    const planners::CSpaceCache::Stats before = cache->stats();
    const PipelineResult result = ManipulationPipeline(geometry, config).run();
    const planners::CSpaceCache::Stats after = cache->stats();
    record.update({{"scene", scene.name},
                   {"seed", config.planning.seed},
                   {"outcome", outcomeName(result.outcome)},
                   {"seconds", result.times.total},
                   {"seconds_checks", result.times.preliminaryChecks},
                   {"seconds_sequencing", result.times.sequencing},
                   {"seconds_arm_planning", result.times.armPlanning},
                   {"seconds_parallelization", result.times.parallelization},
                   {"seconds_frames", result.times.frames + result.times.validation},
                   {"sequences_considered", result.sequencing.sequencesConsidered},
                   {"object_queries", result.sequencing.objectQueries},
                   {"memo_hits", result.sequencing.memoHits},
                   {"arm_stage_attempts", result.sequencing.armStageAttempts},
                   {"cspace_layers_built", after.misses - before.misses},
                   {"cspace_layers_reused", after.hits - before.hits}});
    bool valid = false;
    if (result.plan) {
      valid = validatePlan(scene, *result.plan).valid();
      std::map<std::string, int> events;
      for (const auto& e : result.plan->events) ++events[toString(e.type)];
      std::string sequence;
      for (int o : result.sequence)
        sequence += (sequence.empty() ? "" : " ") + scene.objects[o].name;
      record["makespan"] = result.makespan;
      record["sequential_makespan"] = result.sequentialMakespan;
      record["sequence"] = sequence;
      record["events"] = events;
      if (result.parallelization) record["strategy"] = result.parallelization->strategy;
    } else if (result.searchStopped) {
      record["failure"] = "search_time_limit reached";
      record["search_stopped"] = true;
    } else if (!result.rejections.empty()) {
      // A replay's text points into a list the record does not keep: name its step instead.
      const Rejection& last = lastStepBehind(result.rejections, result.rejections.back());
      record["failure"] = std::string(toString(last.stage)) + ": " + last.reason;
    }
    record["valid"] = valid;
    record["success"] = valid;
    records.push_back(record);
    progress.step(scene.name + " " + setup.label);
  }
  return records;
}

}  // namespace mamp::bench
