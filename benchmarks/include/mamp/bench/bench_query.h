// Turning a suite's queries into planning problems on the shared spaces of core/planning_spaces.h:
// one SpaceInformation per query, identical for every planner that runs it.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>

#include "mamp/bench/suite.h"
#include "mamp/core/scene_geometry.h"

namespace mamp::bench {

struct BenchQuery {
  std::string label;       // for reports, e.g. "koga1992 OBJ_2 | OBJ_1, OBJ_3 at goals"
  std::string experiment;  // the log's experiment name (no spaces)
  SceneGeometryPtr geometry;
  ompl::base::SpaceInformationPtr si;
  std::shared_ptr<ompl::base::ScopedState<>> start, goal;
  /// How close to the goal state a solution must end (SimpleSetup's default: machine epsilon;
  /// OMPL.app problems: their `threshold`, 1e-6 by default).
  double goalThreshold = std::numeric_limits<double>::epsilon();
};

/// Every query of the suite: its listed queries, its random worlds, and the OMPL.app problems
/// found in `omplappDir` (skipped when the folder is empty). Bad names are InputErrors.
std::vector<BenchQuery> buildQueries(const Suite& suite, const std::string& omplappDir);

BenchQuery buildQuery(const Suite& suite, const QuerySpec& spec);

/// An object query on a whole scene (used for random worlds and imported problems): the scene's
/// first object from its initial pose to its goal.
BenchQuery objectQuery(const Scene& scene, const std::string& label);

}  // namespace mamp::bench
