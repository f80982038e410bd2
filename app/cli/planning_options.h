// Planner-configuration options shared by the commands that plan: --plugin, --config, --seed,
// --time-limit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mamp/core/scene.h"
#include "mamp/sequencing/pipeline_config.h"

namespace mamp::cli {

/// --plugin PATH (repeatable), for every command that builds planners.
struct PluginOptions {
  std::vector<std::string> paths;

  void addTo(CLI::App& app);
  /// Loads the plugins of the MAMP_PLUGIN_PATH folders, then the --plugin ones.
  void load() const;
};

struct PlanningOptions {
  PluginOptions plugins;
  std::string configFile;
  std::optional<unsigned> seed;
  std::optional<double> timeLimit;
  bool verbose = false;

  void addTo(CLI::App& app);
  /// Loads the plugins, then reads the scene's planning block, then the --config file over it,
  /// then the command-line values (each `plugins:` list is loaded as it is read). Seeds OMPL's
  /// random numbers and sets its log level before any planner is constructed, then validates
  /// the planners.
  sequencing::PipelineConfig load(const Scene& scene) const;
};

}  // namespace mamp::cli
