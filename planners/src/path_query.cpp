#include "mamp/planners/path_query.h"

#include "mamp/core/timing.h"

#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>

#include <ompl/util/Exception.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/path_check.h"
#include "mamp/planners/path_length_objective.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/planners/potential_field.h"
#include "mamp/planners/time_scale.h"

namespace mamp::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

QueryOutcome solvePathQuery(const ob::SpaceInformationPtr& si, const ob::State* start,
                            const ob::State* goal, const PlannerSpec& spec,
                            const QueryOptions& options) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  const PlannerEntry* entry = findPlanner(spec.type);
  const bool anytime = entry && entry->anytime;
  if (anytime) {
    // A path-length objective whose threshold any path meets: stop at the first solution.
    auto objective = std::make_shared<PathLengthObjective>(si);
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    pdef->setOptimizationObjective(objective);
  }
  ob::PlannerPtr planner = createPlanner(spec, si);
  planner->setProblemDefinition(pdef);

  QueryOutcome outcome;
  outcome.plannerName = planner->getName();
  const auto begin = Clock::now();
  try {
    planner->setup();
  } catch (const ompl::Exception& e) {
    // A planner that cannot work on this space (e.g. a workspace potential on an arm space) is a
    // configuration error at the spec's place.
    throw InputError(spec.where.file, spec.where.line, spec.where.column,
                     "planner " + spec.describe() + " cannot plan on this space: " + e.what());
  }
  // Some anytime planners (LBTRRT, SST) ignore the cost threshold: also stop on an exact solution.
  const double timeLimit = options.timeLimit * plannerTimeScale();
  const ob::PlannerTerminationCondition ptc =
      anytime ? ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(timeLimit),
                                                  ob::exactSolnPlannerTerminationCondition(pdef))
              : ob::timedPlannerTerminationCondition(timeLimit);
  outcome.status = planner->solve(ptc);
  outcome.seconds = secondsSince(begin);
  outcome.solved = outcome.status == ob::PlannerStatus::EXACT_SOLUTION;

  if (const auto* pf = dynamic_cast<const PotentialField*>(planner.get())) {
    outcome.expandedCells = pf->expandedCells();
    outcome.provedInfeasible = pf->provedInfeasible();
    outcome.notFoundAtResolution = pf->answer() == PotentialFieldAnswer::NotFoundAtResolution;
    outcome.potentialField = pf->counts();
  }
  if (const auto* pf = dynamic_cast<const PotentialField*>(planner.get());
      options.countGraph && pf) {
    outcome.graphVertices =
        pf->reachedCells();  // without building a PlannerData of millions of cells
  } else if (options.countGraph) {
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    outcome.graphVertices = data.numVertices();
  }

  if (outcome.solved) {
    checkReturnedPath(*si, pdef->getSolutionPath(), start, goal, spec);  // throws if unsound
    outcome.rawPath =
        std::make_shared<og::PathGeometric>(*pdef->getSolutionPath()->as<og::PathGeometric>());
    outcome.rawLength = outcome.rawPath->length();
    outcome.path = std::make_shared<og::PathGeometric>(*outcome.rawPath);
    if (options.simplify) shortcutPath(*outcome.path);
    outcome.length = outcome.path->length();
  }
  return outcome;
}

std::string describeOutcome(const QueryOutcome& outcome) {
  if (outcome.solved) return "solved";
  if (outcome.provedInfeasible) return "proved infeasible (no path exists)";
  if (outcome.notFoundAtResolution)
    return outcome.potentialField && outcome.potentialField->timeLimit
               ? "no path found at this resolution (time limit)"
               : "no path found at this resolution (refinement limit)";
  switch (static_cast<ob::PlannerStatus::StatusType>(outcome.status)) {
    case ob::PlannerStatus::TIMEOUT:
      return "timeout (no path found in the time limit)";
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      return "timeout (only an approximate path found)";
    case ob::PlannerStatus::INVALID_START:
      return "invalid start";
    case ob::PlannerStatus::INVALID_GOAL:
      return "invalid goal";
    default:
      break;
  }
  return "failed (" + outcome.status.asString() + ")";
}

void shortcutPath(og::PathGeometric& path) {
  auto& states = path.getStates();
  if (states.size() < 3) return;
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<ob::State*> kept{states.front()};
  std::vector<bool> keep(states.size(), false);
  keep.front() = keep.back() = true;
  std::size_t i = 0;
  const std::size_t last = states.size() - 1;
  while (i < last) {
    // Exponential search for a failing jump, then binary search below it.
    std::size_t good = i + 1, step = 2;
    std::size_t bad = last + 1;
    while (i + step <= last) {
      if (si->checkMotion(states[i], states[i + step])) {
        good = i + step;
        step *= 2;
      } else {
        bad = i + step;
        break;
      }
    }
    if (bad == last + 1 && good != last && si->checkMotion(states[i], states[last]))
      good = last;
    else {
      std::size_t hi = std::min(bad, last + 1);
      while (hi - good > 1) {
        const std::size_t mid = (good + hi) / 2;
        if (si->checkMotion(states[i], states[mid]))
          good = mid;
        else
          hi = mid;
      }
    }
    keep[good] = true;
    i = good;
  }
  std::vector<ob::State*> result;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (keep[k])
      result.push_back(states[k]);
    else
      si->freeState(states[k]);
  }
  states = std::move(result);
}

}  // namespace mamp::planners
