#include "mamp/planners/potential_field.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "certified_search.h"
#include "clearance_bubbles.h"
#include "grid_search.h"
#include "mamp/core/ignored_values.h"
#include "mamp/core/object_space.h"
#include "mamp/core/rigid_body_workspace.h"
#include "mamp/core/swept_motion_validator.h"
#include "mamp/core/timing.h"
#include "mamp/planners/cspace/certified_cspace.h"
#include "mamp/planners/cspace/cspace_cache.h"
#include "mamp/planners/distance_potential.h"
#include "mamp/planners/grid_nf1_potential.h"
#include "mamp/planners/workspace_nf1_potential.h"

namespace mamp::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

PotentialField::PotentialField(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "PotentialField"), cache_(CSpaceCache::shared()) {
  specs_.approximateSolutions = false;
  specs_.directed = true;
  specs_.provingSolutionNonExistence = true;  // on a certified space (see the header)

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
  declareParam<bool>("certified", this, &PotentialField::setCertified,
                     &PotentialField::getCertified, "0,1");
  declareParam<unsigned>("max_refinement", this, &PotentialField::setMaxRefinement,
                         &PotentialField::getMaxRefinement, "0:1:8");
  declareParam<bool>("centre_field", this, &PotentialField::setCentreField,
                     &PotentialField::getCentreField, "0,1");
  declareParam<unsigned>("distance_first", this, &PotentialField::setDistanceFirst,
                         &PotentialField::getDistanceFirst, "0:1:1000000");
  declareParam<bool>("keep_cache", this, &PotentialField::setKeepCache,
                     &PotentialField::getKeepCache, "0,1");
  declareParam<unsigned>("proof_after", this, &PotentialField::setProofAfter,
                         &PotentialField::getProofAfter, "0:1:1000000000");
  declareParam<unsigned>("proof_on_stall", this, &PotentialField::setProofOnStall,
                         &PotentialField::getProofOnStall, "0:1:1000000000");
  declareParam<unsigned>("coarse_first", this, &PotentialField::setCoarseFirst,
                         &PotentialField::getCoarseFirst, "0:1:1000000000");
  declareParam<bool>("cspace_nf1", this, &PotentialField::setCSpaceNf1,
                     &PotentialField::getCSpaceNf1, "0,1");
  declareParam<bool>("clearance_bubbles", this, &PotentialField::setClearanceBubbles,
                     &PotentialField::getClearanceBubbles, "0,1");

  addPlannerProgressProperty("expanded cells INTEGER",
                             [this] { return std::to_string(counts_.expanded); });
  addPlannerProgressProperty("validity checks INTEGER",
                             [this] { return std::to_string(counts_.validityChecks); });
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
void PotentialField::setMaxRefinement(unsigned levels) {
  maxRefinement_ = checkedCells("max_refinement", levels, 0, 8);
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

std::vector<bool> PotentialField::valuesTheCheckerIgnores() const {
  const auto* ignoring = dynamic_cast<const IgnoredValues*>(si_->getStateValidityChecker().get());
  return ignoring ? ignoring->ignoredValues() : std::vector<bool>{};
}

void PotentialField::setup() {
  ob::Planner::setup();
  // The last solve's searches refer to the grid about to be replaced.
  certifiedSearch_.reset();
  gridSearch_.reset();
  validity_.reset();
  bubbles_.reset();
  grid_ = std::make_unique<StateGrid>(si_->getStateSpace(), resolution_, valuesTheCheckerIgnores());
  // The potential is built in solve(), inside the time a benchmark measures; choosing it here
  // only reports a potential that cannot work on this space as a setup error.
  potential_.reset();
  finePotential_.reset();
  coarsePotential_.reset();
  if (!customPotential_) potentialKind();
}

void PotentialField::clear() {
  ob::Planner::clear();
  certifiedSearch_.reset();  // before the space it refers to
  cspace_.reset();
  gridSearch_.reset();
  validity_.reset();
  bubbles_.reset();
  counts_ = Counts{};
  answer_ = PotentialFieldAnswer::None;
  potential_.reset();
  finePotential_.reset();
  coarsePotential_.reset();
  if (cache_ && !keepCache_) cache_->clear();
}

std::string PotentialField::potentialKind() const {
  const auto* rigid =
      dynamic_cast<const RigidBodyWorkspaceProvider*>(si_->getStateValidityChecker().get());
  const bool se2 = si_->getStateSpace()->getType() == ob::STATE_SPACE_SE2;
  std::string name = potentialName_;
  if (name == "auto") {
    bool allAngles = true;
    for (const auto& axis : grid_->axes()) allAngles = allAngles && axis.wraps;
    name = rigid && se2 ? "workspace_nf1" : allAngles ? "grid_nf1" : "distance";
  }
  if (name == "workspace_nf1" && (!rigid || !se2))
    throw ompl::Exception(
        "PotentialField: potential 'workspace_nf1' needs an SE(2) space whose validity "
        "checker describes the workspace (a mamp object query)");
  return name;
}

GridPotentialPtr PotentialField::choosePotential(unsigned bitmapCells) const {
  const std::string name = potentialKind();
  if (name == "workspace_nf1") {
    const auto* rigid =
        dynamic_cast<const RigidBodyWorkspaceProvider*>(si_->getStateValidityChecker().get());
    return std::make_shared<WorkspaceNf1Potential>(
        rigid->rigidBodyWorkspace(), bitmapCells,
        arbitration_ == "sum" ? Arbitration::Sum : Arbitration::MinPlusEpsilonMax, epsilon_,
        centreField_);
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

  struct GoalState {
    const ob::SpaceInformationPtr& si;
    ob::State* state;
    explicit GoalState(const ob::SpaceInformationPtr& s) : si(s), state(s->allocState()) {}
    ~GoalState() { si->freeState(state); }
  } goalState(si_);
  goal->sampleGoal(goalState.state);
  if (!si_->isValid(goalState.state)) return ob::PlannerStatus::INVALID_GOAL;

  certifiedSearch_.reset();  // before the space it refers to
  cspace_.reset();
  gridSearch_.reset();
  validity_.reset();
  bubbles_.reset();
  counts_ = Counts{};
  answer_ = PotentialFieldAnswer::None;
  bubbles_ = clearanceBubbles_ ? ClearanceBubbles::forGrid(*grid_, *si_, start) : nullptr;
  if (directConnection_ && directlyConnected(start, goalState.state)) {
    addPath({const_cast<ob::State*>(start), goalState.state});
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  const auto* rigid =
      dynamic_cast<const RigidBodyWorkspaceProvider*>(si_->getStateValidityChecker().get());
  const bool se2 = si_->getStateSpace()->getType() == ob::STATE_SPACE_SE2;
  if (certified_ && rigid && se2) return solveCertified(start, goalState.state, ptc);
  potential_ = fullResolutionPotential();
  return solveOnGrid(start, goalState.state, ptc);
}

GridPotentialPtr PotentialField::builtInPotential(GridPotentialPtr& kept, unsigned bitmapCells) {
  const auto begin = Clock::now();
  if (!kept) kept = choosePotential(bitmapCells);
  counts_.potentialSeconds += secondsSince(begin);
  return kept;
}

GridPotentialPtr PotentialField::fullResolutionPotential() {
  return customPotential_ ? customPotential_ : builtInPotential(finePotential_, bitmapCells_);
}

std::optional<GridResolution> PotentialField::coarseResolution() const {
  // A custom potential may depend on the grid it is given; a grid this coarse already is the
  // first look.
  if (coarseFirst_ == 0 || customPotential_ || potentialKind() != "workspace_nf1" ||
      resolution_.positionCells < 16 || resolution_.thetaCells < 8)
    return std::nullopt;
  GridResolution coarse = resolution_;
  coarse.positionCells /= 2;
  coarse.thetaCells /= 2;
  return coarse;
}

bool PotentialField::directlyConnected(const ob::State* start, const ob::State* goal) {
  const auto* swept = dynamic_cast<const SweptMotionValidator*>(si_->getMotionValidator().get());
  if (bubbles_) {
    // Covering the motion with bubbles may take a quarter as many clearances as the motion
    // check takes states; past that, the check is the cheaper way to an answer.
    const unsigned halvings = swept ? std::max(4u, swept->stepCount(start, goal) / 4) : 16u;
    const bool covered = bubbles_->motionSurelyFree(start, goal, halvings);
    counts_.validityChecks = bubbles_->clearances();
    if (covered) {
      ++counts_.motionsCertified;
      return true;
    }
  }
  ++counts_.motionChecks;
  // Across the whole world, the obstacle in the way is seldom near the start: bisect.
  return swept ? swept->checkMotionBisecting(start, goal) : si_->checkMotion(start, goal);
}

ob::PlannerStatus PotentialField::solveCertified(const ob::State* start, const ob::State* goal,
                                                 const ob::PlannerTerminationCondition& ptc) {
  counts_.certified = true;
  std::optional<SearchAnswer> found;
  // Most queries have a path a grid half as fine finds at an eighth of the cells: look there
  // first, briefly. Its FULL cells are as sound as the full grid's, so a proof there holds too.
  // Its C-space NF1 floods an eighth of the cells too: a stalled search asks for it sooner.
  if (const auto coarse = coarseResolution()) {
    const GridPotentialPtr potential =
        builtInPotential(coarsePotential_, std::max(8u, bitmapCells_ / 2));
    const unsigned halfStall = proofOnStall_ / 2 + proofOnStall_ % 2;
    const SearchAnswer first =
        searchCertified(*coarse, potential, 0, coarseFirst_, halfStall, start, goal, ptc);
    counts_.coarseExpanded = counts_.expanded;
    counts_.coarseRefused = certifiedSearch_->counts().refused;
    counts_.coarseAnswered =
        first == SearchAnswer::Solved || first == SearchAnswer::ProvedInfeasible;
    // A time limit ends the solve; the full grid only takes over a look that gave up.
    if (first != SearchAnswer::DepthLimit && first != SearchAnswer::BudgetSpent)
      found = first;
    else if (ptc)
      found = SearchAnswer::TimeLimit;
  }
  if (!found)
    found = searchCertified(resolution_, fullResolutionPotential(), maxRefinement_, 0,
                            proofOnStall_, start, goal, ptc);
  if (validity_) counts_.validityChecks += validity_->checks();
  switch (*found) {
    case SearchAnswer::Solved: {
      // The path owns the states it is given (no copies of each).
      auto path = std::make_shared<og::PathGeometric>(si_);
      std::vector<ob::State*>& states = path->getStates();
      for (const Pose2& pose : certifiedSearch_->path()) {
        states.push_back(si_->allocState());
        setPose(states.back(), pose);
      }
      // The exact start and goal, not their copies through Pose2 (no rounding at the ends).
      si_->copyState(states.front(), start);
      si_->copyState(states.back(), goal);
      addPath(path);
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
    case SearchAnswer::ProvedInfeasible:
      answer_ = PotentialFieldAnswer::ProvedInfeasible;
      return kInfeasibleStatus;
    case SearchAnswer::TimeLimit:
      counts_.timeLimit = true;
      break;
    case SearchAnswer::DepthLimit:
    case SearchAnswer::BudgetSpent:
      break;
  }
  answer_ = PotentialFieldAnswer::NotFoundAtResolution;
  return ob::PlannerStatus::TIMEOUT;
}

SearchAnswer PotentialField::searchCertified(const GridResolution& resolution,
                                             const GridPotentialPtr& potential,
                                             unsigned maxRefinement, std::uint64_t budget,
                                             unsigned proofOnStall, const ob::State* start,
                                             const ob::State* goal,
                                             const ob::PlannerTerminationCondition& ptc) {
  const auto& body =
      *dynamic_cast<const RigidBodyWorkspaceProvider*>(si_->getStateValidityChecker().get());
  const RigidBodyWorkspace& workspace = body.rigidBodyWorkspace();
  certifiedSearch_.reset();  // it refers to the space about to be replaced
  cspace_ = std::make_unique<CertifiedCSpace>(
      workspace, se2CellGrid(workspace.workspace, resolution.positionCells, resolution.thetaCells),
      cache_);
  potential_ = potential;
  certifiedSearch_ =
      std::make_unique<CertifiedSearch>(si_, *cspace_, body, *potential_, maxRefinement,
                                        proofAfter_, proofOnStall, cspaceNf1_, budget);
  // Start and goal placed; then the potential, then the search.
  std::optional<SearchAnswer> found = certifiedSearch_->begin(start, goal, ptc);
  if (!found) {
    if (!validity_) validity_ = std::make_unique<CellValidity>(*grid_, *si_, start);
    const auto prepareStart = Clock::now();
    const bool prepared = potential_->prepare(*grid_, si_, *validity_, goal, ptc);
    counts_.potentialSeconds += secondsSince(prepareStart);
    found = prepared ? certifiedSearch_->run(ptc) : SearchAnswer::TimeLimit;
  }
  // The space's classes are the last search's; the work is the solve's, every search's.
  const CertifiedCSpace::Stats& built = cspace_->stats();
  counts_.cspaceSeconds += built.seconds;
  counts_.layersBuilt += built.layersBuilt;
  counts_.layersReused += built.layersReused;
  counts_.fullCells = built.fullCells;
  counts_.emptyCells = built.emptyCells;
  counts_.mixedCells = built.mixedCells;
  counts_.cellsClassified += built.cellsClassified;
  const SearchCounts& c = certifiedSearch_->counts();
  counts_.expanded += c.expanded;
  counts_.reached = c.reached;  // the tree getPlannerData gives: the last search's
  counts_.refused += c.refused;
  counts_.validityChecks += c.validityChecks;
  counts_.motionChecks += c.motionChecks;
  counts_.freeMoves += c.freeMoves;
  counts_.splits += c.splits;
  counts_.deepestLevel = c.deepestLevel;
  counts_.distanceCells = c.distanceCells;
  counts_.provedByDistance = c.provedByDistance;
  return *found;
}

ob::PlannerStatus PotentialField::solveOnGrid(const ob::State* start, const ob::State* goal,
                                              const ob::PlannerTerminationCondition& ptc) {
  validity_ = std::make_unique<CellValidity>(*grid_, *si_, start);
  validity_->useBubbles(bubbles_.get());
  auto tally = [this] {
    counts_.expanded += gridSearch_->expanded();
    counts_.reached += gridSearch_->reached();
    counts_.validityChecks = validity_->checks() + (bubbles_ ? bubbles_->clearances() : 0);
    counts_.cellsCertified = validity_->certified();
    counts_.motionChecks += gridSearch_->motionChecks();
    counts_.motionsRecalled += gridSearch_->motionsRecalled();
    counts_.motionsCertified += gridSearch_->motionsCertified();
  };
  // A grid NF1 pays cell checks of its own for the distances it works out. Most transits need a
  // few dozen cells, so the state-space distance goes first, and the NF1 is only used when that
  // search has expanded distance_first cells without reaching the goal.
  // The NF1 search after it meets many of the same moves: what they are is kept between the two.
  bool solved = false;
  std::unique_ptr<MotionMemo> memo;
  if (distanceFirst_ > 0 && !customPotential_ && potentialKind() == "grid_nf1") {
    memo = std::make_unique<MotionMemo>(grid_->cellCount(), grid_->directionCount());
    distanceFirstPotential_ = std::make_shared<DistancePotential>();
    distanceFirstPotential_->prepare(*grid_, si_, *validity_, goal, ptc);
    gridSearch_ = std::make_unique<GridSearch>(si_, *grid_, *distanceFirstPotential_, *validity_,
                                               memo.get(), bubbles_.get());
    const GridSearch::Answer quick = gridSearch_->run(start, goal, ptc, distanceFirst_);
    tally();
    if (quick == GridSearch::Answer::TimeLimit) {
      counts_.timeLimit = true;
      answer_ = PotentialFieldAnswer::NotFoundAtResolution;
      return ob::PlannerStatus::TIMEOUT;
    }
    solved = quick == GridSearch::Answer::Solved;
  }
  if (!solved) {
    const auto prepareStart = Clock::now();
    const bool prepared = potential_->prepare(*grid_, si_, *validity_, goal, ptc);
    counts_.potentialSeconds += secondsSince(prepareStart);
    if (!prepared) {
      counts_.validityChecks = validity_->checks() + (bubbles_ ? bubbles_->clearances() : 0);
      counts_.timeLimit = true;
      answer_ = PotentialFieldAnswer::NotFoundAtResolution;
      return ob::PlannerStatus::TIMEOUT;
    }
    gridSearch_ = std::make_unique<GridSearch>(si_, *grid_, *potential_, *validity_, memo.get(),
                                               bubbles_.get());
    const GridSearch::Answer found = gridSearch_->run(start, goal, ptc);
    tally();
    // grid_nf1 works its distances out during the search: that time is the potential's too.
    if (const auto* lazy = dynamic_cast<const GridNf1Potential*>(potential_.get()))
      counts_.potentialSeconds += lazy->workSeconds();
    if (found != GridSearch::Answer::Solved) {
      counts_.timeLimit = found == GridSearch::Answer::TimeLimit;
      answer_ = PotentialFieldAnswer::NotFoundAtResolution;
      return ob::PlannerStatus::TIMEOUT;
    }
  }
  // Start, the cells' centres, goal; values the grid leaves out go from the start's to the
  // goal's along the path (no check depends on them).
  const std::vector<std::size_t>& cells = gridSearch_->pathCells();
  std::vector<ob::State*> states{si_->cloneState(start)};
  for (std::size_t i = 1; i < cells.size(); ++i) {
    states.push_back(si_->cloneState(start));
    grid_->cellCenter(cells[i], states.back());
  }
  states.push_back(si_->cloneState(goal));
  const std::vector<bool> ignored = valuesTheCheckerIgnores();
  if (std::find(ignored.begin(), ignored.end(), true) != ignored.end() && states.size() > 2) {
    const ob::StateSpacePtr& space = si_->getStateSpace();
    ob::State* along = si_->allocState();
    std::vector<double> reals, ignoredReals;
    for (std::size_t i = 1; i + 1 < states.size(); ++i) {
      space->interpolate(start, goal, static_cast<double>(i) / (states.size() - 1), along);
      space->copyToReals(ignoredReals, along);
      space->copyToReals(reals, states[i]);
      for (std::size_t v = 0; v < reals.size() && v < ignored.size(); ++v)
        if (ignored[v]) reals[v] = ignoredReals[v];
      space->copyFromReals(states[i], reals);
    }
    si_->freeState(along);
  }
  addPath(states);
  for (ob::State* s : states) si_->freeState(s);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void PotentialField::addPath(const std::vector<ob::State*>& states) {
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (const ob::State* s : states) path->append(s);
  addPath(path);
}

void PotentialField::addPath(const std::shared_ptr<og::PathGeometric>& path) {
  pdef_->addSolutionPath(path, false, 0.0, getName());
  answer_ = PotentialFieldAnswer::Solved;
}

void PotentialField::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  // The search tree: every cell reached, with an edge from the cell that reached it. PlannerData
  // tells vertices apart by state pointer, so each vertex gets its own state; decoupling copies
  // them into the PlannerData, after which ours are freed.
  std::vector<ob::State*> owned;
  if (certifiedSearch_) {
    std::map<std::tuple<double, double, double>, ob::State*> byPose;
    auto vertexOf = [&](const Pose2& pose) {
      ob::State*& state = byPose[{pose.x, pose.y, pose.theta}];
      if (!state) {
        state = si_->allocState();
        owned.push_back(state);
        setPose(state, pose);
      }
      return ob::PlannerDataVertex(state);
    };
    data.addStartVertex(vertexOf(certifiedSearch_->startPose()));
    certifiedSearch_->forEachTreeEdge(
        [&](const Pose2& from, const Pose2& to) { data.addEdge(vertexOf(from), vertexOf(to)); });
  } else if (gridSearch_) {
    const auto& parents = gridSearch_->parentDirections();
    std::unordered_map<std::size_t, ob::State*> states;
    auto vertexOf = [&](std::size_t cell) {
      ob::State*& state = states[cell];
      if (!state) {
        state = si_->allocState();
        owned.push_back(state);
        // Values the grid leaves out are zero here: PlannerData needs a whole state.
        si_->getStateSpace()->copyFromReals(
            state, std::vector<double>(si_->getStateSpace()->getValueLocations().size(), 0.0));
        grid_->cellCenter(cell, state);
      }
      return ob::PlannerDataVertex(state);
    };
    for (std::size_t cell = 0; cell < parents.size(); ++cell) {
      const std::uint8_t direction = parents[cell];
      if (direction == 0) continue;
      if (direction == GridSearch::kRoot) {
        data.addStartVertex(vertexOf(cell));
        continue;
      }
      const std::size_t parent = grid_->neighbour(cell, StateGrid::opposite(direction - 1u));
      data.addEdge(vertexOf(parent), vertexOf(cell));
    }
  }
  data.decoupleFromPlanner();
  for (ob::State* s : owned) si_->freeState(s);
}

}  // namespace mamp::planners
