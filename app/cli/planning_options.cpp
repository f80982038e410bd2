#include "cli/planning_options.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace mamp::cli {

void PlanningOptions::addTo(CLI::App& app) {
  app.add_option("--config", configFile, "Planner configuration file (YAML; overrides the scene's planning block)");
  app.add_option("--seed", seed, "Random seed for the sampling planners")->check(CLI::Range(1u, 0xffffffffu));
  app.add_option("--time-limit", timeLimit, "Seconds per path query")->check(CLI::PositiveNumber);
  app.add_flag("-v,--verbose", verbose, "Show OMPL's log messages");
}

planners::PlanningConfig PlanningOptions::load(const Scene& scene, const std::vector<std::string>& laterKeys) const {
  planners::PlanningConfig config;
  planners::readPlanningConfig(YamlReader(scene.planning.sourceFile), scene.planning.node, config, laterKeys);
  if (!configFile.empty()) {
    const YamlReader reader(configFile);
    planners::readPlanningConfig(reader, reader.parseFile(), config, laterKeys);
  }
  if (seed) config.seed = *seed;
  if (timeLimit) config.timeLimit = *timeLimit;
  // Seeding only repeats runs if it happens before the first RNG, i.e. the first planner.
  ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(config.seed);
  planners::validatePlanningConfig(config);
  return config;
}

}  // namespace mamp::cli
