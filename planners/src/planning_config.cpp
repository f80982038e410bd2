#include "mamp/planners/planning_config.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "mamp/core/input_error.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/planners/plugin_loader.h"

namespace mamp::planners {

namespace {
SourceLocation locationOf(const YamlReader& reader, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {reader.file(), 0, 0};
  return {reader.file(), mark.line + 1, mark.column + 1};
}

/// `plugins: [PATH, ...]`: each path relative to the folder of the file that names it.
void readPlugins(const YamlReader& reader, const YAML::Node& node, PlanningConfig& config) {
  reader.expectSequence(node, "plugins (a list of plugin files)");
  const std::filesystem::path folder = std::filesystem::path(reader.file()).parent_path();
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::filesystem::path named = reader.string(node[i], "a plugin path");
    const std::string path = named.is_absolute() ? named.string() : (folder / named).string();
    loadPlugin(path, locationOf(reader, node[i]));
    config.plugins.push_back(path);
  }
}
}  // namespace

const std::vector<std::string>& planningConfigKeys() {
  static const std::vector<std::string> keys = {"object_planner", "arm_planner",    "time_limit",
                                                "seed",           "collision_step", "clearance",
                                                "simplify",       "plugins"};
  return keys;
}

double resolvedCollisionStep(const PlanningConfig& config, const Aabb2& workspace) {
  return mamp::resolvedCollisionStep({config.collisionStep}, workspace);
}

double resolvedClearance(const PlanningConfig& config, const Aabb2& workspace) {
  return config.clearance >= 0.0 ? config.clearance
                                 : 0.5 * resolvedCollisionStep(config, workspace);
}

PlannerSpec readPlannerSpec(const YamlReader& reader, const YAML::Node& node,
                            const std::string& what) {
  PlannerSpec spec;
  spec.where = locationOf(reader, node);
  if (node.IsScalar()) {
    spec.type = reader.string(node, what);
  } else {
    if (!node.IsMap())
      reader.fail(node, what + " must be a planner name or a mapping {type: NAME, <param>: value}");
    spec.type = reader.string(reader.require(node, "type", what), what + " type");
    spec.where = locationOf(reader, node["type"]);
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar())
        reader.fail(entry.first, "a key in " + what + " must be a parameter name");
      const std::string key = entry.first.Scalar();
      if (!seen.insert(key).second)
        reader.fail(entry.first,
                    "duplicate key '" + key + "' in " + what + "; each key may appear only once");
      if (key == "type") continue;
      spec.params.push_back({key,
                             reader.scalarText(entry.second, what + " parameter '" + key + "'"),
                             locationOf(reader, entry.first)});
    }
  }
  return spec;
}

void validatePlanningConfig(const PlanningConfig& config, const Aabb2& workspace) {
  validatePlannerSpec(config.objectPlanner);
  validatePlannerSpec(config.armPlanner);
  const double side =
      std::min(workspace.max.x() - workspace.min.x(), workspace.max.y() - workspace.min.y());
  const auto fail = [&](const SourceLocation& where, const std::string& problem) {
    throw InputError(where.file, where.line, where.column, problem);
  };
  const auto text = [](double value) {
    std::ostringstream out;
    out << value;
    return out.str();
  };
  if (config.collisionStep > 0.0 && (config.collisionStep < kMinStepFraction * side ||
                                     config.collisionStep > kMaxStepFraction * side))
    fail(config.collisionStepWhere,
         "collision_step " + text(config.collisionStep) + " does not suit a workspace whose " +
             "shorter side is " + text(side) + ": expected between " +
             text(kMinStepFraction * side) + " and " + text(kMaxStepFraction * side));
  if (config.clearance > kMaxStepFraction * side)
    fail(config.clearanceWhere, "clearance " + text(config.clearance) +
                                    " does not suit a workspace whose shorter side is " +
                                    text(side) + ": expected at most " +
                                    text(kMaxStepFraction * side));
}

void readPlanningConfig(const YamlReader& reader, const YAML::Node& node, PlanningConfig& config,
                        const std::vector<std::string>& laterKeys) {
  if (!node || node.IsNull()) return;
  std::vector<std::string> allowed = planningConfigKeys();
  allowed.insert(allowed.end(), laterKeys.begin(), laterKeys.end());
  reader.expectMapping(node, "the planning configuration", allowed);
  // First: the planner keys may name what the plugins add.
  if (const auto n = node["plugins"]) readPlugins(reader, n, config);
  if (const auto n = node["object_planner"])
    config.objectPlanner = readPlannerSpec(reader, n, "object_planner");
  if (const auto n = node["arm_planner"])
    config.armPlanner = readPlannerSpec(reader, n, "arm_planner");
  if (const auto n = node["time_limit"])
    config.timeLimit = reader.positiveNumber(n, "time_limit (seconds per query)");
  if (const auto n = node["seed"])
    config.seed = static_cast<unsigned>(reader.integerInRange(n, "seed", 1, 0xffffffffLL));
  if (const auto n = node["collision_step"]) {
    config.collisionStep = reader.positiveNumber(n, "collision_step");
    config.collisionStepWhere = locationOf(reader, n);
  }
  if (const auto n = node["clearance"]) {
    config.clearance = reader.number(n, "clearance");
    config.clearanceWhere = locationOf(reader, n);
    if (config.clearance < 0.0) reader.fail(n, "clearance must be zero or positive");
  }
  if (const auto n = node["simplify"]) config.simplify = reader.boolean(n, "simplify");
}

}  // namespace mamp::planners
