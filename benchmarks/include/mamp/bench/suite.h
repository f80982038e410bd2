// Benchmark suites (benchmarks/suites/*.yaml, format in docs/benchmarks.md): which queries or
// scenes, which planners or planner configurations, how many runs, the limits and the seed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mamp/planners/planner_spec.h"

namespace mamp::bench {

/// A planner to compare, under the name it gets in the logs and reports.
struct BenchPlanner {
  std::string label;
  planners::PlannerSpec spec;
  std::string notRun;  // when not empty: listed in the report as not run, for this reason
};

/// One path query. Object queries move `object` with `atGoal` at their goals and the rest at
/// their initial poses (a sequencing step); arm queries move `arm` between two configurations.
struct QuerySpec {
  enum class Kind { Object, Arm };
  Kind kind = Kind::Object;
  std::string scene;  // path, relative to the suite file's folder or the working directory
  std::string object;
  std::vector<std::string> atGoal;
  bool graspable = false;  // object queries: validity also asks graspability, as arm planning does
  std::string arm;
  std::optional<std::vector<double>> armStart;  // nothing: the rest configuration
  std::optional<std::vector<double>> armGoal;   // nothing: a grasp of `graspObject`
  std::string graspObject;
  bool graspAtGoal = false;  // the grasp at the object's goal (else at its initial pose)
  std::string label;         // the experiment's name in logs and reports
};

struct RandomWorlds {
  int count = 0;
  unsigned seed = 1;
  int obstacles = 10;
};

/// Random arm transit queries on a scene: the other arms at random collision-free configurations,
/// the moving arm between two random free configurations that the straight joint-space motion
/// cannot join (so every query needs a real search).
struct RandomArmQueries {
  std::string scene;
  std::string arm;
  int count = 0;
  unsigned seed = 1;
};

/// A planner configuration of the pipeline suite: a --config file, under a label.
struct PipelineSetup {
  std::string label;
  std::string configFile;
};

/// Generated scenes for a pipeline suite (mamp generate's generator): `scenes` per pair of an
/// object count and an arm count, seeded from `seed`; a quarter of the objects take two arms.
struct GeneratedScenes {
  std::vector<int> objects;
  std::vector<int> arms;
  int scenes = 1;
  int obstacles = 2;
  int pockets = 1;
  int graspPoints = 2;
  unsigned seed = 1;
};

struct Suite {
  enum class Kind { Ompl, Pipeline };

  std::string name;
  std::string file;
  Kind kind = Kind::Ompl;
  int runs = 10;
  double timeLimit = 5.0;     // seconds per run
  double memoryLimit = 4096;  // MB per run
  unsigned seed = 1;
  bool simplify = true;
  bool firstSolution = true;  // anytime planners stop at their first solution
  /// Warm runs: PotentialField keeps its C-space cache across runs (keep_cache), so runs after the
  /// first reuse the layers it built. Off by default: every run starts cold.
  bool warm = false;
  /// An optimization objective for every query instead (OMPL.app cfgs): "length",
  /// "max_min_clearance" or "mechanical_work", with its cost threshold (OMPL's default when
  /// absent). With neither this nor first_solution the planners use their own defaults.
  std::string objective;
  std::optional<double> objectiveThreshold;
  std::vector<BenchPlanner> planners;
  std::vector<QuerySpec> queries;
  RandomWorlds randomWorlds;
  std::vector<RandomArmQueries> randomArmQueries;
  std::vector<std::string> omplapp;          // problem .cfg names, looked up in --omplapp DIR
  std::vector<std::string> scenes;           // pipeline suite
  std::optional<GeneratedScenes> generated;  // pipeline suite, beside or instead of `scenes`
  std::vector<PipelineSetup> setups;         // pipeline suite
  bool timeLimitGiven = false;  // pipeline suites apply time_limit only when the file gives it
  /// Pipeline suites: the search_time_limit of every run (seconds), over the configs' own.
  std::optional<double> searchTimeLimit;
};

/// Reads a suite; every problem is an InputError at its place in the file.
Suite loadSuite(const std::string& path);

/// `path` as written in the suite: relative to the suite file's folder if it exists there, else
/// to the working directory.
std::string resolvePath(const Suite& suite, const std::string& path);

}  // namespace mamp::bench
