// The planner configuration: which planner plans object paths and which plans arm paths, with
// their parameters, the time limit per query, the seed, and the collision-checking step. Read from
// a scene's `planning:` block and/or a --config file holding the same mapping; the file wins
// where both set a key (docs/planners.md documents every key).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mamp/core/aabb.h"
#include "mamp/core/yaml_reader.h"
#include "mamp/planners/planner_spec.h"

namespace mamp::planners {

struct PlanningConfig {
  PlannerSpec objectPlanner;          // default: pf
  PlannerSpec armPlanner;             // default: pf
  double timeLimit = 10.0;            // seconds per path query
  unsigned seed = 1;                  // OMPL's random seed
  double collisionStep = 0.0;         // 0: 1 % of the workspace's shorter side
  double clearance = -1.0;            // < 0: half the collision step
  SourceLocation collisionStepWhere;  // where they were set, for errors against the workspace
  SourceLocation clearanceWhere;
  bool simplify = true;              // shortcut paths after planning
  std::vector<std::string> plugins;  // the plugins named by `plugins:` keys, loaded when read
};

/// The collision step and clearance in effect for a workspace.
double resolvedCollisionStep(const PlanningConfig& config, const Aabb2& workspace);
double resolvedClearance(const PlanningConfig& config, const Aabb2& workspace);

/// The keys this layer reads from a planning mapping.
const std::vector<std::string>& planningConfigKeys();

/// Applies the settings in `node` (a planning mapping; null is empty) on top of `config`. Keys in
/// `laterKeys` belong to a later stage and are left alone; any other unknown key is an error.
/// The plugins a `plugins:` list names (paths relative to the reader's file) are loaded at once,
/// so that the planners they add can be named; a bad one is an error at its place in the list.
void readPlanningConfig(const YamlReader& reader, const YAML::Node& node, PlanningConfig& config,
                        const std::vector<std::string>& laterKeys = {});

/// Checks that both planners exist and accept their parameters (constructs them on a stand-in
/// space, so call it after seeding OMPL's random numbers), and that the collision step and the
/// clearance suit the workspace: the step between kMinStepFraction and kMaxStepFraction of its
/// shorter side, the clearance below kMaxStepFraction of it.
void validatePlanningConfig(const PlanningConfig& config, const Aabb2& workspace);

inline constexpr double kMinStepFraction = 1e-4;  // finer makes every motion check ~1e4 states
inline constexpr double kMaxStepFraction = 0.25;  // coarser skips over whole obstacles

/// Reads one planner: a name ("RRTConnect") or a mapping {type: RRTConnect, range: 0.5, ...}.
PlannerSpec readPlannerSpec(const YamlReader& reader, const YAML::Node& node,
                            const std::string& what);

}  // namespace mamp::planners
