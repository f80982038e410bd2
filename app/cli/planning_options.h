// Planner-configuration options shared by the commands that plan: --config, --seed, --time-limit.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "mamp/core/scene.h"
#include "mamp/planners/planning_config.h"

namespace mamp::cli {

struct PlanningOptions {
  std::string configFile;
  std::optional<unsigned> seed;
  std::optional<double> timeLimit;
  bool verbose = false;

  void addTo(CLI::App& app);
  /// The scene's planning block, then the --config file over it, then the command-line values;
  /// `laterKeys` are keys a later stage reads from the same mapping. Seeds OMPL's random numbers
  /// and sets its log level before any planner is constructed, then validates the planners.
  planners::PlanningConfig load(const Scene& scene, const std::vector<std::string>& laterKeys = {}) const;
};

}  // namespace mamp::cli
