// One path query, planned by whichever planner a spec names, on a SpaceInformation built by
// core/planning_spaces.h: the piece every later stage (sequencing, arm planning, benchmarks, the
// `mamp query` command) calls.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "mamp/planners/planner_spec.h"
#include "mamp/planners/potential_field.h"

namespace mamp::planners {

struct QueryOptions {
  double timeLimit = 10.0;
  bool simplify = true;
  bool countGraph = false;  // fill graphVertices (builds the planner's PlannerData: not free)
};

struct QueryOutcome {
  ompl::base::PlannerStatus status;
  bool solved = false;            // an exact solution was found
  bool provedInfeasible = false;  // the planner proved no solution exists (PotentialField)
  /// PotentialField only: it neither solved nor proved within its time or refinement limit.
  bool notFoundAtResolution = false;
  std::optional<PotentialField::Counts> potentialField;  // what PotentialField did
  double seconds = 0.0;
  std::shared_ptr<ompl::geometric::PathGeometric> rawPath;
  std::shared_ptr<ompl::geometric::PathGeometric> path;  // simplified if asked, else the raw path
  double rawLength = 0.0;
  double length = 0.0;
  std::uint64_t expandedCells = 0;  // PotentialField only
  std::size_t graphVertices = 0;    // vertices of the planner's graph (tree, roadmap, grid)
  std::string plannerName;
};

/// Plans from `start` to `goal`. Anytime planners are told to stop at their first solution.
QueryOutcome solvePathQuery(const ompl::base::SpaceInformationPtr& si,
                            const ompl::base::State* start, const ompl::base::State* goal,
                            const PlannerSpec& spec, const QueryOptions& options);

/// "solved", "proved infeasible (no path exists)", "no path found at this resolution (time
/// limit)", "timeout (no path found in the time limit)", ...
std::string describeOutcome(const QueryOutcome& outcome);

/// Deterministic shortcutting: from each kept state, jump to the farthest later state the motion
/// validator accepts (exponential then binary search). Keeps the path valid; never lengthens it.
void shortcutPath(ompl::geometric::PathGeometric& path);

}  // namespace mamp::planners
