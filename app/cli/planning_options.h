// Planner-configuration options shared by the commands that plan: --config, --seed, --time-limit.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "mamp/core/scene.h"
#include "mamp/sequencing/pipeline_config.h"

namespace mamp::cli {

struct PlanningOptions {
  std::string configFile;
  std::optional<unsigned> seed;
  std::optional<double> timeLimit;
  bool verbose = false;

  void addTo(CLI::App& app);
  /// The scene's planning block, then the --config file over it, then the command-line values.
  /// Seeds OMPL's random numbers and sets its log level before any planner is constructed, then
  /// validates the planners.
  sequencing::PipelineConfig load(const Scene& scene) const;
};

}  // namespace mamp::cli
