#include "cli/planning_options.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cli/option_checks.h"
#include "mamp/planners/plugin_loader.h"

namespace mamp::cli {

void PluginOptions::addTo(CLI::App& app) {
  app.add_option("--plugin", paths,
                 "Load a plugin's planners and potentials (a shared library, docs/plugins.md; "
                 "repeatable). MAMP_PLUGIN_PATH folders are loaded too");
}

void PluginOptions::load() const {
  planners::loadPluginsFromEnvironment();
  for (const auto& path : paths) planners::loadPlugin(path, planners::SourceLocation("--plugin"));
}

void PlanningOptions::addTo(CLI::App& app) {
  plugins.addTo(app);
  app.add_option("--config", configFile,
                 "Planner configuration file (YAML; overrides the scene's planning block)");
  app.add_option("--seed", seed, "Random seed for the sampling planners")
      ->check(CLI::Range(1u, 0xffffffffu));
  app.add_option("--time-limit", timeLimit, "Seconds per path query")
      ->check(positiveFiniteNumber());
  app.add_flag("-v,--verbose", verbose, "Show OMPL's log messages");
}

sequencing::PipelineConfig PlanningOptions::load(const Scene& scene) const {
  plugins.load();
  sequencing::PipelineConfig config;
  sequencing::readPipelineConfig(YamlReader(scene.planning.sourceFile), scene.planning.node,
                                 config);
  if (!configFile.empty()) {
    const YamlReader reader(configFile);
    sequencing::readPipelineConfig(reader, reader.parseFile(), config);
  }
  if (seed) config.planning.seed = *seed;
  if (timeLimit) config.planning.timeLimit = *timeLimit;
  // Seeding only repeats runs if it happens before the first RNG, i.e. the first planner.
  ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(config.planning.seed);
  planners::validatePlanningConfig(config.planning, scene.workspace);
  return config;
}

}  // namespace mamp::cli
