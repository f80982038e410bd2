#include "mamp/planners/path_check.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <ompl/geometric/PathGeometric.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::string text(const ob::SpaceInformation& si, const ob::State* state) {
  std::vector<double> reals;
  si.getStateSpace()->copyToReals(reals, state);
  std::ostringstream out;
  out << "(";
  for (std::size_t i = 0; i < reals.size(); ++i) out << (i ? ", " : "") << reals[i];
  out << ")";
  return out.str();
}

}  // namespace

std::optional<std::string> pathProblem(const ob::SpaceInformation& si, const ob::Path* path,
                                       const ob::State* start, const ob::State* goal) {
  if (!path) return "it reports a solution but gives no path";
  const auto* geometric = dynamic_cast<const og::PathGeometric*>(path);
  if (!geometric) return "its path is not a geometric path (ompl::geometric::PathGeometric)";
  const std::size_t count = geometric->getStateCount();
  const auto state = [&](std::size_t i) { return geometric->getState(static_cast<unsigned>(i)); };
  if (count == 0) return "its path has no states";
  // Equal up to rounding: planners copy the start and goal states into their paths.
  const double tolerance = 1e-9 * std::max(1.0, si.getMaximumExtent());
  if (si.distance(state(0), start) > tolerance)
    return "its path starts at " + text(si, state(0)) + ", not at the start " + text(si, start);
  if (si.distance(state(count - 1), goal) > tolerance)
    return "its path ends at " + text(si, state(count - 1)) + ", not at the goal " + text(si, goal);
  for (std::size_t i = 0; i < count; ++i)
    if (!si.satisfiesBounds(state(i)) || !si.isValid(state(i)))
      return "state " + std::to_string(i) + " of its path, " + text(si, state(i)) +
             ", is not valid";
  for (std::size_t i = 0; i + 1 < count; ++i)
    if (!si.checkMotion(state(i), state(i + 1)))
      return "the motion from state " + std::to_string(i) + " " + text(si, state(i)) +
             " to state " + std::to_string(i + 1) + " " + text(si, state(i + 1)) +
             " is not valid (it collides, or leaves the space, between them)";
  return std::nullopt;
}

void checkReturnedPath(const ob::SpaceInformation& si, const ob::PathPtr& path,
                       const ob::State* start, const ob::State* goal, const PlannerSpec& spec) {
  const auto problem = pathProblem(si, path.get(), start, goal);
  if (!problem) return;
  const PlannerEntry* entry = findPlanner(spec.type);
  const std::string name = entry ? entry->name : spec.type;
  const Origin origin = plannerOrigin(name);
  const std::string message = "planner '" + name + "' (" + origin.describe() +
                              ") returned a path that mamp rejects: " + *problem;
  if (origin.kind == Origin::Kind::BuiltIn)
    throw std::logic_error(message + " (a bug in mamp: please report it)");
  throw InputError(origin.place(), 0, 0, message);
}

}  // namespace mamp::planners
