// The whole pipeline's configuration: the planners' settings (planners/planning_config.h) plus
// the keys of the later stages, read from the same `planning:` mapping (docs/planners.md).
#pragma once

#include <string>
#include <vector>

#include "mamp/core/aabb.h"
#include "mamp/planners/planning_config.h"

namespace mamp::sequencing {

struct PipelineConfig {
  planners::PlanningConfig planning;
  double maxJointSpeed = 1.0;  // rad/s, every joint
  double maxStep = 0.0;        // plan frame density; 0: 1 % of the workspace's shorter side
  bool parallelize = true;     // motion parallelization (paper, section 6)
  std::string parallelizer =
      "best";  // backward (the paper's) | forward | best (both, keep the shorter)
  /// Threads making the parallelizer's candidates at once (the results do not depend on it);
  /// 0: one per core.
  int parallelizerThreads = 0;
  /// Seconds the sequencing and arm-planning search may take in all; 0: no limit. Past it the
  /// search stops and reports no plan found (a plan may exist).
  double searchTimeLimit = 0.0;
};

/// Keys read here in addition to planners::planningConfigKeys().
const std::vector<std::string>& pipelineConfigKeys();

/// Applies `node` (a planning mapping) on top of `config`; unknown keys are errors.
void readPipelineConfig(const YamlReader& reader, const YAML::Node& node, PipelineConfig& config);

double resolvedMaxStep(const PipelineConfig& config, const Aabb2& workspace);

}  // namespace mamp::sequencing
