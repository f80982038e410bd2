// What an OMPL.app problem file (`.cfg`) says, read the way OMPL.app's benchmark program reads
// it (its BenchmarkOptions: boost::program_options over the INI text of cfg_file.h):
//   [problem]   name, robot, world, start.x/y/theta, goal.x/y/theta, volume.min/max.x/y, and
//               optionally threshold (the goal tolerance), objective, objective.threshold,
//               control (a kinodynamic problem);
//   [benchmark] time_limit, mem_limit, run_count (and output, save_paths);
//   [planner]   one `name=` line per planner instance (names repeat for several instances) and
//               `name.param=value` lines that set a parameter of the latest instance of `name`
//               (`name.name=` is the instance's label).
// Kinodynamic (`control =`) and 3-D (`start.z`, `*.axis.*`) problems are refused with
// NotPlanarProblem; unknown sections and keys are warned about and skipped.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mamp/core/aabb.h"
#include "mamp/core/input_error.h"
#include "mamp/core/math.h"

namespace mamp::import {

/// A problem mamp cannot import because it is not a geometric planar one: a kinodynamic problem
/// (OMPL.app plans it with controls) or a 3-D one. Bad input all the same (exit 2), but a folder
/// import reports it as skipped rather than broken.
class NotPlanarProblem : public InputError {
 public:
  using InputError::InputError;
};

/// A warning about the input, at a line of the file (0: the whole file).
struct ImportWarning {
  int line = 0;
  std::string text;
};

/// One planner instance of the [planner] section.
struct OmplAppPlanner {
  struct Param {
    std::string key;
    std::string value;
    int line = 0;
  };
  std::string type;            // the cfg's name for it, lower case ("rrtstar")
  std::string label;           // `type.name=`, or "" (OMPL.app then uses the planner's own name)
  int line = 0;                // where the instance starts
  bool knownToOmplApp = true;  // one of the names OMPL.app's benchmark program allocates
  std::vector<Param> params;   // without `name`
};

struct OmplAppProblem {
  std::string cfgFile;
  std::string name;       // [problem] name (the cfg's stem when absent)
  std::string robotMesh;  // resolved against the cfg's folder
  std::string worldMesh;
  int robotLine = 0;  // lines of the `robot` and `world` keys, for error messages
  int worldLine = 0;
  Pose2 start;
  Pose2 goal;
  Aabb2 volume;  // volume.min/max .x/.y: the bounds of the robot's reference point

  double goalThreshold = 1e-6;  // [problem] threshold (OMPL.app's default 1e-6)
  std::string objective;        // "", "length", "max_min_clearance" or "mechanical_work"
  std::optional<double> objectiveThreshold;  // [problem] objective.threshold
  int objectiveLine = 0;

  int benchmarkLine = 0;              // the [benchmark] header (0: none)
  std::optional<double> timeLimit;    // [benchmark] time_limit (seconds per run)
  std::optional<double> memoryLimit;  // [benchmark] mem_limit (MB)
  std::optional<int> runCount;        // [benchmark] run_count

  std::vector<OmplAppPlanner> planners;  // in file order
  std::vector<ImportWarning> warnings;
};

/// Reads and checks the `.cfg`. A missing file, a missing or repeated [problem] or [benchmark]
/// key, a value that is not a finite number (or a positive whole number for run_count) is an
/// InputError at the file and line; a kinodynamic or 3-D problem is a NotPlanarProblem.
OmplAppProblem readOmplAppConfig(const std::string& cfgFile);

/// The planner names OMPL.app's benchmark program knows (its KNOWN_PLANNERS), lower case.
const std::vector<std::string>& omplAppPlannerNames();

}  // namespace mamp::import
