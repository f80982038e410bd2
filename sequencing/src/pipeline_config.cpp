#include "mamp/sequencing/pipeline_config.h"

#include "mamp/core/planning_spaces.h"

namespace mamp::sequencing {

const std::vector<std::string>& pipelineConfigKeys() {
  static const std::vector<std::string> keys = {"max_joint_speed",      "max_step",
                                                "parallelize",          "parallelizer",
                                                "parallelizer_threads", "search_time_limit"};
  return keys;
}

void readPipelineConfig(const YamlReader& reader, const YAML::Node& node, PipelineConfig& config) {
  planners::readPlanningConfig(reader, node, config.planning, pipelineConfigKeys());
  if (!node || node.IsNull()) return;
  if (const auto n = node["max_joint_speed"])
    config.maxJointSpeed = reader.positiveNumber(n, "max_joint_speed (rad/s)");
  if (const auto n = node["max_step"]) config.maxStep = reader.positiveNumber(n, "max_step");
  if (const auto n = node["parallelize"]) config.parallelize = reader.boolean(n, "parallelize");
  if (const auto n = node["search_time_limit"]) {
    config.searchTimeLimit = reader.number(n, "search_time_limit (s)");
    if (!(config.searchTimeLimit >= 0.0))
      reader.fail(
          n, "search_time_limit must be 0 (no limit) or a number of seconds, found " + n.Scalar());
  }
  if (const auto n = node["parallelizer_threads"]) {
    const double threads = reader.number(n, "parallelizer_threads");
    if (!(threads >= 0.0 && threads <= 256.0) || threads != static_cast<int>(threads))
      reader.fail(n,
                  "parallelizer_threads must be a whole number from 0 (one per core) to 256, "
                  "found " +
                      n.Scalar());
    config.parallelizerThreads = static_cast<int>(threads);
  }
  if (const auto n = node["parallelizer"]) {
    config.parallelizer = reader.string(n, "parallelizer");
    if (config.parallelizer != "backward" && config.parallelizer != "forward" &&
        config.parallelizer != "best")
      reader.fail(
          n, "parallelizer must be backward, forward or best, found '" + config.parallelizer + "'");
  }
}

double resolvedMaxStep(const PipelineConfig& config, const Aabb2& workspace) {
  return config.maxStep > 0.0 ? config.maxStep : defaultCollisionStep(workspace);
}

}  // namespace mamp::sequencing
