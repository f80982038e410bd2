#include "mamp/planners/planning_config.h"

#include "mamp/core/planning_spaces.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::planners {

namespace {
SourceLocation locationOf(const YamlReader& reader, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {reader.file(), 0, 0};
  return {reader.file(), mark.line + 1, mark.column + 1};
}
}  // namespace

const std::vector<std::string>& planningConfigKeys() {
  static const std::vector<std::string> keys = {"object_planner", "arm_planner",    "time_limit",
                                                "seed",           "collision_step", "clearance",
                                                "simplify"};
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
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (key == "type") continue;
      spec.params.push_back({key,
                             reader.scalarText(entry.second, what + " parameter '" + key + "'"),
                             locationOf(reader, entry.first)});
    }
  }
  return spec;
}

void validatePlanningConfig(const PlanningConfig& config) {
  validatePlannerSpec(config.objectPlanner);
  validatePlannerSpec(config.armPlanner);
}

void readPlanningConfig(const YamlReader& reader, const YAML::Node& node, PlanningConfig& config,
                        const std::vector<std::string>& laterKeys) {
  if (!node || node.IsNull()) return;
  std::vector<std::string> allowed = planningConfigKeys();
  allowed.insert(allowed.end(), laterKeys.begin(), laterKeys.end());
  reader.expectMapping(node, "the planning configuration", allowed);
  if (const auto n = node["object_planner"])
    config.objectPlanner = readPlannerSpec(reader, n, "object_planner");
  if (const auto n = node["arm_planner"])
    config.armPlanner = readPlannerSpec(reader, n, "arm_planner");
  if (const auto n = node["time_limit"])
    config.timeLimit = reader.positiveNumber(n, "time_limit (seconds per query)");
  if (const auto n = node["seed"])
    config.seed = static_cast<unsigned>(reader.integerInRange(n, "seed", 1, 0xffffffffLL));
  if (const auto n = node["collision_step"])
    config.collisionStep = reader.positiveNumber(n, "collision_step");
  if (const auto n = node["clearance"]) {
    config.clearance = reader.number(n, "clearance");
    if (config.clearance < 0.0) reader.fail(n, "clearance must be zero or positive");
  }
  if (const auto n = node["simplify"]) config.simplify = reader.boolean(n, "simplify");
}

}  // namespace mamp::planners
