#include <filesystem>

#include "mamp/bench/suite.h"
#include "mamp/core/yaml_reader.h"
#include "mamp/planners/planning_config.h"

namespace mamp::bench {

namespace {

std::vector<std::string> strings(const YamlReader& reader, const YAML::Node& node,
                                 const std::string& what) {
  reader.expectSequence(node, what);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(reader.string(node[i], what + " element " + std::to_string(i)));
  return out;
}

BenchPlanner readPlanner(const YamlReader& reader, const YAML::Node& node) {
  BenchPlanner planner;
  YAML::Node spec = node;
  if (node.IsMap() && node["label"]) {
    planner.label = reader.string(node["label"], "planner label");
    spec = YAML::Clone(node);
    spec.remove("label");
  }
  planner.spec = planners::readPlannerSpec(reader, spec, "a suite planner");
  if (planner.label.empty()) planner.label = planner.spec.describe();
  return planner;
}

QuerySpec readQuery(const YamlReader& reader, const YAML::Node& node) {
  reader.expectMapping(
      node, "a query",
      {"scene", "object", "at_goal", "graspable", "arm", "start", "goal", "label"});
  QuerySpec q;
  q.scene = reader.string(reader.require(node, "scene", "a query"), "query scene");
  if (node["object"] && node["arm"])
    reader.fail(node, "a query moves either an object or an arm, not both");
  if (node["object"]) {
    q.kind = QuerySpec::Kind::Object;
    q.object = reader.string(node["object"], "query object");
    if (node["at_goal"]) q.atGoal = strings(reader, node["at_goal"], "at_goal");
    if (node["graspable"]) q.graspable = reader.boolean(node["graspable"], "graspable");
    if (node["start"] || node["goal"])
      reader.fail(node, "object queries go from the initial pose to the goal: no start/goal keys");
  } else if (node["arm"]) {
    q.kind = QuerySpec::Kind::Arm;
    q.arm = reader.string(node["arm"], "query arm");
    if (const auto s = node["start"]; s && !(s.IsScalar() && s.Scalar() == "rest"))
      q.armStart = reader.numbers(s, "arm start [q1, q2, q3] (or rest)", 3);
    const YAML::Node goal = reader.require(node, "goal", "an arm query");
    if (goal.IsMap()) {
      reader.expectMapping(goal, "an arm goal", {"grasp", "pose"});
      q.graspObject = reader.string(reader.require(goal, "grasp", "an arm goal"), "grasped object");
      if (goal["pose"]) {
        const std::string pose = reader.string(goal["pose"], "grasp pose");
        if (pose != "initial" && pose != "goal")
          reader.fail(goal["pose"], "grasp pose must be initial or goal");
        q.graspAtGoal = pose == "goal";
      }
    } else {
      q.armGoal =
          reader.numbers(goal, "arm goal [q1, q2, q3] or {grasp: OBJECT, pose: initial|goal}", 3);
    }
  } else {
    reader.fail(node, "a query needs 'object' (an object query) or 'arm' (an arm transit query)");
  }
  if (node["label"]) q.label = reader.string(node["label"], "query label");
  return q;
}

std::vector<int> counts(const YamlReader& reader, const YAML::Node& node, const std::string& what,
                        int lo, int hi) {
  reader.expectSequence(node, what);
  std::vector<int> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(static_cast<int>(
        reader.integerInRange(node[i], what + " element " + std::to_string(i), lo, hi)));
  if (out.empty()) reader.fail(node, what + " must list at least one count");
  return out;
}

GeneratedScenes readGenerated(const YamlReader& reader, const YAML::Node& node) {
  reader.expectMapping(
      node, "generated",
      {"objects", "arms", "scenes", "obstacles", "pockets", "grasp_points", "seed"});
  GeneratedScenes g;
  g.objects = counts(reader, reader.require(node, "objects", "generated"), "objects", 1, 40);
  g.arms = counts(reader, reader.require(node, "arms", "generated"), "arms", 1, 4);
  if (const auto n = node["scenes"])
    g.scenes = static_cast<int>(reader.integerInRange(n, "scenes (per size)", 1, 1000));
  if (const auto n = node["obstacles"])
    g.obstacles = static_cast<int>(reader.integerInRange(n, "obstacles", 0, 40));
  if (const auto n = node["pockets"])
    g.pockets = static_cast<int>(reader.integerInRange(n, "pockets", 0, 2));
  if (const auto n = node["grasp_points"])
    g.graspPoints = static_cast<int>(reader.integerInRange(n, "grasp_points", 1, 2));
  if (const auto n = node["seed"])
    g.seed = static_cast<unsigned>(reader.integerInRange(n, "seed", 1, 0xffffffffLL));
  return g;
}

}  // namespace

Suite loadSuite(const std::string& path) {
  const YamlReader reader(path);
  const YAML::Node root = reader.parseFile();
  reader.expectMapping(
      root, "the suite",
      {"name", "kind", "runs", "time_limit", "search_time_limit", "memory_limit", "seed",
       "simplify", "first_solution", "warm", "planners", "queries", "random_worlds",
       "random_arm_queries", "omplapp", "scenes", "generated", "configs"});
  Suite suite;
  suite.file = path;
  suite.name = reader.string(reader.require(root, "name", "the suite"), "suite name");
  const std::string kind = reader.string(reader.require(root, "kind", "the suite"), "suite kind");
  if (kind == "ompl")
    suite.kind = Suite::Kind::Ompl;
  else if (kind == "pipeline")
    suite.kind = Suite::Kind::Pipeline;
  else
    reader.fail(root["kind"], "suite kind must be ompl or pipeline, found '" + kind + "'");
  if (const auto n = root["runs"])
    suite.runs = static_cast<int>(reader.integerInRange(n, "runs", 1, 100000));
  if (const auto n = root["time_limit"]) {
    suite.timeLimit = reader.positiveNumber(n, "time_limit (seconds per run)");
    suite.timeLimitGiven = true;
  }
  if (const auto n = root["search_time_limit"]) {
    if (suite.kind != Suite::Kind::Pipeline)
      reader.fail(n, "search_time_limit bounds a pipeline run; an ompl suite has time_limit");
    suite.searchTimeLimit = reader.positiveNumber(n, "search_time_limit (seconds per run)");
  }
  if (const auto n = root["memory_limit"])
    suite.memoryLimit = reader.positiveNumber(n, "memory_limit (MB)");
  if (const auto n = root["seed"])
    suite.seed = static_cast<unsigned>(reader.integerInRange(n, "seed", 1, 0xffffffffLL));
  if (const auto n = root["simplify"]) suite.simplify = reader.boolean(n, "simplify");
  if (const auto n = root["first_solution"])
    suite.firstSolution = reader.boolean(n, "first_solution");
  if (const auto n = root["warm"]) suite.warm = reader.boolean(n, "warm");

  if (suite.kind == Suite::Kind::Ompl) {
    const YAML::Node list = reader.require(root, "planners", "an ompl suite");
    reader.expectSequence(list, "planners");
    for (const auto& p : list) suite.planners.push_back(readPlanner(reader, p));
    if (const auto n = root["queries"]) {
      reader.expectSequence(n, "queries");
      for (const auto& q : n) suite.queries.push_back(readQuery(reader, q));
    }
    if (const auto n = root["random_worlds"]) {
      reader.expectMapping(n, "random_worlds", {"count", "seed", "obstacles"});
      suite.randomWorlds.count =
          static_cast<int>(reader.integer(reader.require(n, "count", "random_worlds"), "count"));
      if (n["seed"])
        suite.randomWorlds.seed =
            static_cast<unsigned>(reader.integer(n["seed"], "random_worlds seed"));
      if (n["obstacles"])
        suite.randomWorlds.obstacles =
            static_cast<int>(reader.integer(n["obstacles"], "obstacles"));
      if (suite.randomWorlds.count < 0 || suite.randomWorlds.obstacles < 0)
        reader.fail(n, "random_worlds counts must not be negative");
    }
    if (const auto n = root["random_arm_queries"]) {
      reader.expectSequence(n, "random_arm_queries");
      for (const auto& q : n) {
        reader.expectMapping(q, "random arm queries", {"scene", "arm", "count", "seed"});
        RandomArmQueries r;
        r.scene = reader.string(reader.require(q, "scene", "random arm queries"), "scene");
        r.arm = reader.string(reader.require(q, "arm", "random arm queries"), "arm");
        r.count = static_cast<int>(reader.integerInRange(
            reader.require(q, "count", "random arm queries"), "count", 1, 10000));
        if (q["seed"])
          r.seed = static_cast<unsigned>(reader.integerInRange(q["seed"], "seed", 1, 0xffffffffLL));
        suite.randomArmQueries.push_back(r);
      }
    }
    if (const auto n = root["omplapp"]) suite.omplapp = strings(reader, n, "omplapp");
    if (suite.queries.empty() && suite.randomWorlds.count == 0 && suite.omplapp.empty() &&
        suite.randomArmQueries.empty())
      reader.fail(root, "the suite has no queries, random_worlds or omplapp problems");
  } else {
    if (root["scenes"]) suite.scenes = strings(reader, root["scenes"], "scenes");
    if (const auto n = root["generated"]) suite.generated = readGenerated(reader, n);
    if (suite.scenes.empty() && !suite.generated)
      reader.fail(root, "a pipeline suite needs 'scenes' (files) or 'generated' (scene sizes)");
    const YAML::Node configs = reader.require(root, "configs", "a pipeline suite");
    reader.expectSequence(configs, "configs");
    for (const auto& c : configs) {
      reader.expectMapping(c, "a pipeline configuration", {"label", "file"});
      suite.setups.push_back({reader.string(reader.require(c, "label", "a configuration"), "label"),
                              reader.string(reader.require(c, "file", "a configuration"), "file")});
    }
  }
  return suite;
}

std::string resolvePath(const Suite& suite, const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::path(path).is_absolute()) return path;
  const fs::path besideSuite = fs::path(suite.file).parent_path() / path;
  if (fs::exists(besideSuite)) return besideSuite.string();
  return path;
}

}  // namespace mamp::bench
