// The check every path a planner returns goes through before mamp uses it: planners are trusted
// to search, not to be right (a plugin's is someone else's code). The path must start at the
// start, end at the goal, and every state and every motion between consecutive states must pass
// the SpaceInformation's validity checker and motion validator, the same ones the planners use.
#pragma once

#include <optional>
#include <string>

#include <ompl/base/Path.h>
#include <ompl/base/SpaceInformation.h>

#include "mamp/planners/planner_spec.h"

namespace mamp::planners {

/// What is wrong with `path` as a path from `start` to `goal`, or nothing when it is sound.
std::optional<std::string> pathProblem(const ompl::base::SpaceInformation& si,
                                       const ompl::base::Path* path, const ompl::base::State* start,
                                       const ompl::base::State* goal);

/// Throws when `path`, returned by the planner `spec` names as an exact solution, is not sound:
/// an InputError at the planner's origin (its plugin's path) naming the planner and the problem,
/// or, for a built-in planner, a std::logic_error (a bug in mamp).
void checkReturnedPath(const ompl::base::SpaceInformation& si, const ompl::base::PathPtr& path,
                       const ompl::base::State* start, const ompl::base::State* goal,
                       const PlannerSpec& spec);

}  // namespace mamp::planners
