#include "weighted_astar.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <mamp/planners/cell_validity.h>

namespace mamp_examples {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using mamp::planners::CellValidity;
using mamp::planners::StateGrid;

WeightedAstar::WeightedAstar(const ob::SpaceInformationPtr& si) : ob::Planner(si, "WeightedAstar") {
  specs_.approximateSolutions = false;
  specs_.directed = true;
  declareParam<double>("weight", this, &WeightedAstar::setWeight, &WeightedAstar::getWeight,
                       "1.:0.1:10.");
  declareParam<unsigned>("position_cells", this, &WeightedAstar::setPositionCells,
                         &WeightedAstar::getPositionCells, "2:1:4096");
  declareParam<unsigned>("theta_cells", this, &WeightedAstar::setThetaCells,
                         &WeightedAstar::getThetaCells, "4:1:4096");
  declareParam<unsigned>("joint_cells", this, &WeightedAstar::setJointCells,
                         &WeightedAstar::getJointCells, "4:1:4096");
  addPlannerProgressProperty("expanded cells INTEGER",
                             [this] { return std::to_string(expanded_); });
}

WeightedAstar::~WeightedAstar() {
  freePath();
}

void WeightedAstar::setWeight(double weight) {
  if (!(weight >= 1.0 && std::isfinite(weight)))
    throw ompl::Exception("weight must be at least 1 (1 is plain A*)");
  weight_ = weight;
}

void WeightedAstar::setup() {
  ob::Planner::setup();
  grid_ = std::make_unique<StateGrid>(si_->getStateSpace(), resolution_);
}

void WeightedAstar::clear() {
  ob::Planner::clear();
  expanded_ = 0;
  freePath();
}

void WeightedAstar::freePath() {
  for (ob::State* s : path_) si_->freeState(s);
  path_.clear();
}

void WeightedAstar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["expanded cells INTEGER"] = std::to_string(expanded_);
  for (std::size_t i = 0; i + 1 < path_.size(); ++i)
    data.addEdge(ob::PlannerDataVertex(path_[i]), ob::PlannerDataVertex(path_[i + 1]));
}

ob::PlannerStatus WeightedAstar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  auto* goalRegion = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goalRegion) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  const ob::State* start = pdef_->getStartState(0);
  if (!si_->isValid(start)) return ob::PlannerStatus::INVALID_START;
  ob::State* goal = si_->allocState();
  ob::State* from = si_->allocState();
  ob::State* to = si_->allocState();
  const auto release = [&] {
    for (ob::State* s : {goal, from, to}) si_->freeState(s);
  };
  goalRegion->sampleGoal(goal);
  if (!si_->isValid(goal)) {
    release();
    return ob::PlannerStatus::INVALID_GOAL;
  }

  const StateGrid& grid = *grid_;
  CellValidity validity(grid, *si_, start);
  const std::size_t startCell = grid.cellOf(start), goalCell = grid.cellOf(goal);
  constexpr std::uint8_t kUnseen = 0xff;
  std::vector<double> cost(grid.cellCount(), std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> reachedBy(grid.cellCount(), kUnseen);  // the step into each cell
  std::vector<bool> closed(grid.cellCount(), false);

  struct Open {
    double f;
    std::uint64_t order;  // ties: first pushed first, so runs repeat exactly
    std::size_t cell;
    bool operator>(const Open& o) const { return f != o.f ? f > o.f : order > o.order; }
  };
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  std::uint64_t order = 0;
  // The start cell stands for the exact start state, every other cell for its centre.
  const auto stateOf = [&](std::size_t cell, ob::State* out) {
    if (cell == startCell)
      si_->copyState(out, start);
    else
      grid.cellCenter(cell, out);
  };
  cost[startCell] = 0.0;
  open.push({weight_ * si_->distance(start, goal), order++, startCell});

  ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
  std::size_t last = StateGrid::kNoCell;
  while (!open.empty() && !ptc()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.cell]) continue;
    closed[top.cell] = true;
    ++expanded_;
    stateOf(top.cell, from);
    if (grid.adjacentOrSame(top.cell, goalCell) && si_->checkMotion(from, goal)) {
      last = top.cell;
      break;
    }
    for (unsigned d = 0; d < grid.directionCount(); ++d) {
      const std::size_t next = grid.neighbour(top.cell, d);
      if (next == StateGrid::kNoCell || closed[next] || !validity.valid(next)) continue;
      grid.cellCenter(next, to);
      const double g = cost[top.cell] + si_->distance(from, to);
      if (g >= cost[next] || !si_->checkMotion(from, to)) continue;
      cost[next] = g;
      reachedBy[next] = static_cast<std::uint8_t>(d);
      open.push({g + weight_ * si_->distance(to, goal), order++, next});
    }
  }

  if (last != StateGrid::kNoCell) {
    freePath();
    std::vector<std::size_t> cells{last};
    while (cells.back() != startCell)
      cells.push_back(grid.neighbour(cells.back(), StateGrid::opposite(reachedBy[cells.back()])));
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (auto it = cells.rbegin(); it != cells.rend(); ++it) {
      stateOf(*it, from);
      path->append(from);
    }
    path->append(goal);
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
      path_.push_back(si_->cloneState(path->getState(static_cast<unsigned>(i))));
    pdef_->addSolutionPath(path, false, 0.0, getName());
    status = ob::PlannerStatus::EXACT_SOLUTION;
  } else if (open.empty()) {
    // Every cell reachable from the start was expanded: no path at this grid's resolution.
    OMPL_INFORM("%s: no path at this resolution (%llu cells expanded)", getName().c_str(),
                static_cast<unsigned long long>(expanded_));
    status = ob::PlannerStatus::ABORT;
  }
  release();
  return status;
}

}  // namespace mamp_examples
