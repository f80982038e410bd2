#include "mamp/planners/potential_field.h"

#include "mamp/core/timing.h"

#include <cmath>
#include <queue>
#include <unordered_map>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "mamp/core/rigid_body_workspace.h"
#include "mamp/planners/distance_potential.h"
#include "mamp/planners/grid_nf1_potential.h"
#include "mamp/planners/workspace_nf1_potential.h"

namespace mamp::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

PotentialField::PotentialField(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "PotentialField") {
  specs_.approximateSolutions = false;
  specs_.directed = true;
  specs_.provingSolutionNonExistence = true;  // exhausting the reachable grid proves it

  declareParam<unsigned>("position_cells", this, &PotentialField::setPositionCells,
                         &PotentialField::getPositionCells, "2:1:4096");
  declareParam<unsigned>("theta_cells", this, &PotentialField::setThetaCells,
                         &PotentialField::getThetaCells, "4:1:4096");
  declareParam<unsigned>("joint_cells", this, &PotentialField::setJointCells,
                         &PotentialField::getJointCells, "4:1:4096");
  declareParam<std::string>("potential", this, &PotentialField::setPotentialName,
                            &PotentialField::getPotentialName);
  declareParam<std::string>("arbitration", this, &PotentialField::setArbitration,
                            &PotentialField::getArbitration);
  declareParam<double>("epsilon", this, &PotentialField::setEpsilon, &PotentialField::getEpsilon,
                       "0.:0.01:1.");
  declareParam<unsigned>("bitmap_cells", this, &PotentialField::setBitmapCells,
                         &PotentialField::getBitmapCells, "8:1:8192");
  declareParam<bool>("direct_connection", this, &PotentialField::setDirectConnection,
                     &PotentialField::getDirectConnection, "0,1");

  addPlannerProgressProperty("expanded cells INTEGER",
                             [this] { return std::to_string(expanded_); });
  addPlannerProgressProperty("validity checks INTEGER",
                             [this] { return std::to_string(validityChecks_); });
}

PotentialField::~PotentialField() = default;

namespace {
unsigned checkedCells(const char* what, unsigned cells, unsigned low, unsigned high) {
  if (cells < low || cells > high)
    throw ompl::Exception(std::string(what) + " must be from " + std::to_string(low) + " to " +
                          std::to_string(high) + "; got " + std::to_string(cells));
  return cells;
}
}  // namespace

void PotentialField::setPositionCells(unsigned cells) {
  resolution_.positionCells = checkedCells("position_cells", cells, 2, 4096);
}
void PotentialField::setThetaCells(unsigned cells) {
  resolution_.thetaCells = checkedCells("theta_cells", cells, 4, 4096);
}
void PotentialField::setJointCells(unsigned cells) {
  resolution_.jointCells = checkedCells("joint_cells", cells, 4, 4096);
}
void PotentialField::setBitmapCells(unsigned cells) {
  bitmapCells_ = checkedCells("bitmap_cells", cells, 8, 8192);
}

void PotentialField::setEpsilon(double epsilon) {
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) throw ompl::Exception("epsilon must be from 0 to 1");
  epsilon_ = epsilon;
}

void PotentialField::setPotentialName(const std::string& name) {
  if (name != "auto" && name != "workspace_nf1" && name != "grid_nf1" && name != "distance")
    throw ompl::Exception(
        "potential must be one of auto, workspace_nf1, grid_nf1, distance; got '" + name + "'");
  potentialName_ = name;
}

void PotentialField::setArbitration(const std::string& arbitration) {
  if (arbitration != "sum" && arbitration != "min_eps_max")
    throw ompl::Exception("arbitration must be sum or min_eps_max; got '" + arbitration + "'");
  arbitration_ = arbitration;
}

void PotentialField::setup() {
  ob::Planner::setup();
  grid_ = std::make_unique<StateGrid>(si_->getStateSpace(), resolution_);
  potential_ = customPotential_ ? customPotential_ : choosePotential();
}

void PotentialField::clear() {
  ob::Planner::clear();
  parentDirection_.clear();
  parentDirection_.shrink_to_fit();
  expanded_ = validityChecks_ = motionChecks_ = reached_ = 0;
  potentialSeconds_ = 0.0;
  provedInfeasible_ = false;
  startCell_ = StateGrid::kNoCell;
}

GridPotentialPtr PotentialField::choosePotential() const {
  const auto* rigid =
      dynamic_cast<const RigidBodyWorkspaceProvider*>(si_->getStateValidityChecker().get());
  const bool se2 = si_->getStateSpace()->getType() == ob::STATE_SPACE_SE2;
  std::string name = potentialName_;
  if (name == "auto") {
    bool allAngles = true;
    for (const auto& axis : grid_->axes()) allAngles = allAngles && axis.wraps;
    name = rigid && se2 ? "workspace_nf1" : allAngles ? "grid_nf1" : "distance";
  }
  if (name == "workspace_nf1") {
    if (!rigid || !se2)
      throw ompl::Exception(
          "PotentialField: potential 'workspace_nf1' needs an SE(2) space whose validity "
          "checker describes the workspace (a mamp object query)");
    return std::make_shared<WorkspaceNf1Potential>(
        rigid->rigidBodyWorkspace(), bitmapCells_,
        arbitration_ == "sum" ? Arbitration::Sum : Arbitration::MinPlusEpsilonMax, epsilon_);
  }
  if (name == "grid_nf1") return std::make_shared<GridNf1Potential>();
  return std::make_shared<DistancePotential>();
}

ob::PlannerStatus PotentialField::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goal) {
    OMPL_ERROR("%s: the goal must be sampleable (e.g. a goal state)", getName().c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  const ob::State* start = pis_.nextStart();
  if (!start) return ob::PlannerStatus::INVALID_START;

  // Scratch states live for the whole solve, so the loop below never allocates per cell.
  struct Scratch {
    const ob::SpaceInformationPtr& si;
    ob::State *goal, *current, *next;
    explicit Scratch(const ob::SpaceInformationPtr& s)
        : si(s), goal(s->allocState()), current(s->allocState()), next(s->allocState()) {}
    ~Scratch() {
      si->freeState(goal);
      si->freeState(current);
      si->freeState(next);
    }
  } scratch(si_);
  goal->sampleGoal(scratch.goal);
  if (!si_->isValid(scratch.goal)) return ob::PlannerStatus::INVALID_GOAL;

  expanded_ = validityChecks_ = motionChecks_ = reached_ = 0;
  potentialSeconds_ = 0.0;
  provedInfeasible_ = false;
  if (directConnection_) {
    ++motionChecks_;
    if (si_->checkMotion(start, scratch.goal)) {
      auto path = std::make_shared<og::PathGeometric>(si_, start, scratch.goal);
      pdef_->addSolutionPath(path, false, 0.0, getName());
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
  }

  const StateGrid& grid = *grid_;
  CellValidity validity(grid, *si_);
  const auto prepareStart = Clock::now();
  const bool prepared = potential_->prepare(grid, si_, validity, scratch.goal, ptc);
  potentialSeconds_ = secondsSince(prepareStart);
  if (!prepared) {
    validityChecks_ = validity.checks();
    return ob::PlannerStatus::TIMEOUT;
  }

  parentDirection_.assign(grid.cellCount(), 0);
  const std::size_t goalCell = grid.cellOf(scratch.goal);
  startCell_ = grid.cellOf(start);
  parentDirection_[startCell_] = kRootDirection;
  reached_ = 1;

  std::vector<OpenCell> storage;
  storage.reserve(1u << 14);
  std::priority_queue<OpenCell, std::vector<OpenCell>, std::greater<OpenCell>> open(
      std::greater<OpenCell>(), std::move(storage));
  std::uint64_t order = 0;
  open.push({potential_->value(startCell_, start), order++, startCell_});

  ob::PlannerStatus status = kInfeasibleStatus;
  while (!open.empty()) {
    if ((expanded_ & 63u) == 0) {
      validityChecks_ = validity.checks();  // keeps the progress property live
      if (ptc) {
        status = ob::PlannerStatus::TIMEOUT;
        break;
      }
    }
    const std::size_t cell = open.top().cell;
    open.pop();
    ++expanded_;
    const ob::State* current = start;
    if (cell != startCell_) {
      grid.cellCenter(cell, scratch.current);
      current = scratch.current;
    }
    if (grid.adjacentOrSame(cell, goalCell)) {
      ++motionChecks_;
      if (si_->checkMotion(current, scratch.goal)) {
        pdef_->addSolutionPath(tracePath(cell, start, scratch.goal), false, 0.0, getName());
        status = ob::PlannerStatus::EXACT_SOLUTION;
        break;
      }
    }
    for (unsigned d = 0; d < grid.directionCount(); ++d) {
      const std::size_t n = grid.neighbour(cell, d);
      if (n == StateGrid::kNoCell || parentDirection_[n] != 0 || !validity.valid(n)) continue;
      grid.cellCenter(n, scratch.next);
      ++motionChecks_;
      if (!si_->checkMotion(current, scratch.next)) continue;  // another parent may still reach n
      parentDirection_[n] = static_cast<std::uint8_t>(d + 1);
      ++reached_;
      double u = potential_->value(n, scratch.next);
      // A potential may rule out a cell next to the goal cell (a wavefront only steps along one
      // axis), yet the straight connection to the goal from it may be free: keep such cells.
      if (!std::isfinite(u) && grid.adjacentOrSame(n, goalCell)) u = 0.0;
      if (std::isfinite(u)) open.push({u, order++, n});
    }
  }
  validityChecks_ = validity.checks();
  provedInfeasible_ = status == kInfeasibleStatus;
  return status;
}

ob::PathPtr PotentialField::tracePath(std::size_t lastCell, const ob::State* start,
                                      const ob::State* goal) const {
  std::vector<std::size_t> cells;
  for (std::size_t cell = lastCell; cell != startCell_;) {
    cells.push_back(cell);
    cell = grid_->neighbour(cell, StateGrid::opposite(parentDirection_[cell] - 1u));
  }
  auto path = std::make_shared<og::PathGeometric>(si_);
  path->append(start);
  ob::State* center = si_->allocState();
  for (auto it = cells.rbegin(); it != cells.rend(); ++it) {
    grid_->cellCenter(*it, center);
    path->append(center);
  }
  si_->freeState(center);
  path->append(goal);
  return path;
}

void PotentialField::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (!grid_ || parentDirection_.empty()) return;
  // The search tree: every cell reached, with an edge from the cell that reached it. PlannerData
  // tells vertices apart by state pointer, so each cell gets its own state; decoupling copies
  // them into the PlannerData, after which ours are freed.
  std::unordered_map<std::size_t, ob::State*> states;
  auto vertexOf = [&](std::size_t cell) {
    ob::State*& state = states[cell];
    if (!state) {
      state = si_->allocState();
      grid_->cellCenter(cell, state);
    }
    return ob::PlannerDataVertex(state);
  };
  for (std::size_t cell = 0; cell < parentDirection_.size(); ++cell) {
    const std::uint8_t direction = parentDirection_[cell];
    if (direction == 0) continue;
    if (direction == kRootDirection) {
      data.addStartVertex(vertexOf(cell));
      continue;
    }
    const std::size_t parent = grid_->neighbour(cell, StateGrid::opposite(direction - 1u));
    data.addEdge(vertexOf(parent), vertexOf(cell));
  }
  data.decoupleFromPlanner();
  for (auto& entry : states) si_->freeState(entry.second);
}

}  // namespace mamp::planners
