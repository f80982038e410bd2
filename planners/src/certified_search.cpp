#include "certified_search.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "mamp/core/object_space.h"
#include "mamp/planners/cspace/passable_connectivity.h"

namespace mamp::planners {

namespace ob = ompl::base;

namespace {

/// Direction index of a level-0 step (dx, dy, dt), each in {-1, 0, 1}: 0..26, 13 being no step.
unsigned directionOf(int dx, int dy, int dt) {
  return static_cast<unsigned>((dx + 1) + 3 * (dy + 1) + 9 * (dt + 1));
}

int wrappedStep(std::uint32_t from, std::uint32_t to, std::uint32_t cells) {
  if (to == from) return 0;
  if (to == (from + 1) % cells) return 1;
  return -1;
}

}  // namespace

CertifiedSearch::CertifiedSearch(const ob::SpaceInformationPtr& si, CertifiedCSpace& space,
                                 const RigidBodyWorkspaceProvider& body,
                                 const GridPotential& potential, unsigned maxLevel,
                                 std::uint64_t proofAfter, std::uint64_t proofOnStall,
                                 bool cspaceNf1, std::uint64_t budget)
    : si_(si),
      space_(space),
      body_(body),
      potential_(potential),
      maxLevel_(std::min(maxLevel, CellKey::kMaxLevel)),
      proofAfter_(proofAfter),
      proofOnStall_(proofOnStall),
      budget_(budget),
      cspaceNf1_(cspaceNf1),
      constrained_(body.rigidBodyWorkspace().hasConstraints),
      tree_(space.grid()),
      levelZeroFlags_(space.grid().levelZeroCount()),
      levelZeroParent_(space.grid().levelZeroCount()),  // all kNoParent
      levelZeroPotential_(space.grid().levelZeroCount() <= kMostValuedCells
                              ? new double[space.grid().levelZeroCount()]
                              : nullptr),
      from_(si->allocState()),
      to_(si->allocState()),
      probe_(si->allocState()) {}

CertifiedSearch::~CertifiedSearch() {
  si_->freeState(from_);
  si_->freeState(to_);
  si_->freeState(probe_);
}

CellClass CertifiedSearch::classOf(const CellKey& leaf) {
  const CellClass c = leaf.level() == 0 ? space_.levelZeroClass(leaf.x(), leaf.y(), leaf.t())
                                        : tree_.childClass(leaf);
  // An untrusted classification (the start or goal leaf FULL) is never used to skip a cell.
  return (!trusted_ && c == CellClass::Full) ? CellClass::Mixed : c;
}

std::uint8_t& CertifiedSearch::flags(const CellKey& leaf) {
  if (leaf.level() == 0) return levelZeroFlags_[tree_.slot(leaf)];
  return fine_[leaf].flags;
}

std::uint8_t CertifiedSearch::flagsOf(const CellKey& leaf) const {
  if (leaf.level() == 0) return levelZeroFlags_[tree_.slot(leaf)];
  const auto found = fine_.find(leaf);
  return found == fine_.end() ? 0 : found->second.flags;
}

void CertifiedSearch::setParent(const CellKey& leaf, const CellKey& parent, bool fromRoot) {
  if (leaf.level() != 0) {
    LeafState& s = fine_[leaf];
    s.parent = parent;
    s.fromRoot = fromRoot;
    return;
  }
  std::uint8_t& code = levelZeroParent_[tree_.slot(leaf)];
  if (fromRoot) {
    code = kRootParent;
    return;
  }
  if (parent.level() == 0) {
    const Se2CellGrid& g = space_.grid();
    const int dx = wrappedStep(parent.x(), leaf.x(), g.cellsX + 1);
    const int dy = wrappedStep(parent.y(), leaf.y(), g.cellsY + 1);
    const int dt = wrappedStep(parent.t(), leaf.t(), g.cellsTheta);
    code = static_cast<std::uint8_t>(directionOf(dx, dy, dt));
    return;
  }
  code = kFarParent;
  farParents_[leaf] = {0, parent, false};
}

bool CertifiedSearch::parentOf(const CellKey& leaf, CellKey& parent) const {
  if (leaf.level() != 0) {
    const LeafState& s = fine_.at(leaf);
    parent = s.parent;
    return !s.fromRoot;
  }
  const std::uint8_t code = levelZeroParent_[tree_.slot(leaf)];
  if (code == kRootParent) return false;
  if (code == kFarParent) {
    parent = farParents_.at(leaf).parent;
    return true;
  }
  const Se2CellGrid& g = space_.grid();
  const int dx = static_cast<int>(code % 3) - 1, dy = static_cast<int>((code / 3) % 3) - 1,
            dt = static_cast<int>(code / 9) - 1;
  const int cells = static_cast<int>(g.cellsTheta);
  parent =
      CellKey::make(0, static_cast<std::uint32_t>(static_cast<int>(leaf.x()) - dx),
                    static_cast<std::uint32_t>(static_cast<int>(leaf.y()) - dy),
                    static_cast<std::uint32_t>((static_cast<int>(leaf.t()) - dt + cells) % cells));
  return true;
}

Pose2 CertifiedSearch::poseOf(const CellKey& leaf, bool root) const {
  return root ? startPose_ : space_.grid().centre(leaf);
}

bool CertifiedSearch::centreValid(const CellKey& leaf) {
  std::uint8_t& f = flags(leaf);
  if (!(f & kChecked)) {
    bool valid;
    const Pose2 centre = space_.grid().centre(leaf);
    if (classOf(leaf) == CellClass::Empty) {
      valid = !constrained_ || body_.satisfiesConstraints(centre);
    } else {
      setPose(probe_, centre);
      ++counts_.validityChecks;
      valid = si_->isValid(probe_);
    }
    f |= kChecked | (valid ? kValid : 0);
  }
  return f & kValid;
}

bool CertifiedSearch::freeMove(const OpenEntry& e, CellClass cellClass) {
  // Both EMPTY and of one size: the straight move between their centres stays in their union.
  return !e.fromRoot && !constrained_ && cellClass == CellClass::Empty &&
         e.parent.level() == e.cell.level() && classOf(e.parent) == CellClass::Empty;
}

bool CertifiedSearch::motionValid(const OpenEntry& e) {
  if (freeMove(e, classOf(e.cell))) {
    ++counts_.freeMoves;
    return true;
  }
  setPose(from_, poseOf(e.parent, e.fromRoot));
  setPose(to_, space_.grid().centre(e.cell));
  ++counts_.motionChecks;
  return si_->checkMotion(from_, to_);
}

void CertifiedSearch::push(const CellKey& cell, const CellKey& parent, bool fromRoot) {
  // Classified when it comes to the top (classifyFront): most neighbours never do.
  if (flagsOf(cell) & kReached) return;  // flagsOf: no state made for a cell only pushed
  const double u = keyOf(cell);
  if (!std::isfinite(u)) return;
  open_.push_back({u, kUnclassified, order_++, cell, parent, fromRoot});
  std::push_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
}

void CertifiedSearch::classifyFront() {
  // An entry comes to the top before every other of its potential and order, so the entries
  // taken, and the tops the search compares, are those of classifying each entry when it is
  // pushed: FULL cells dropped, and a second move into a cell queued for a free one.
  while (!open_.empty() && open_.front().rank == kUnclassified) {
    std::pop_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
    OpenEntry e = open_.back();
    open_.pop_back();
    const CellClass c = classOf(e.cell);
    if (c == CellClass::Full) continue;
    if (freeMove(e, c)) {
      std::uint8_t& f = flags(e.cell);
      if (f & kQueued) continue;
      f |= kQueued;
    }
    e.rank = c == CellClass::Empty ? kEmptyRank : kMixedRank;
    open_.push_back(e);
    std::push_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
  }
}

double CertifiedSearch::potentialValue(const CellKey& cell) {
  auto value = [&] {
    setPose(probe_, space_.grid().centre(cell));
    return potential_.value(space_.grid().levelZeroIndex(cell), probe_);
  };
  if (cell.level() != 0 || !levelZeroPotential_) return value();
  const std::size_t slot = tree_.slot(cell);
  std::uint8_t& f = levelZeroFlags_[slot];
  if (!(f & kValued)) {
    levelZeroPotential_[slot] = value();
    f |= kValued;
  }
  return levelZeroPotential_[slot];
}

double CertifiedSearch::potentialAt(const CellKey& cell) {
  const double u = potentialValue(cell);
  if (!distance_ || !std::isfinite(u)) return u;  // infinite: the potential rules the cell out
  const std::uint16_t steps = distance_->steps(cell);
  if (steps == CSpaceDistance::kUnreached) return std::numeric_limits<double>::infinity();
  // Within one cost, the potential mapped into (0, 1), increasing with it.
  return steps + 0.5 + 0.5 * u / (1.0 + std::abs(u));
}

double CertifiedSearch::keyOf(const CellKey& cell) {
  const double u = potentialAt(cell);
  if (std::isfinite(u)) return u;
  // A potential may rule out a leaf next to the goal's whose straight move to the goal is free.
  return tree_.touch(cell, goalLeaf_) ? 0.0 : u;
}

bool CertifiedSearch::wantsCSpaceDistance() const {
  // Its memory (about 23 bits a cell while the wave runs) is not spent on giant grids.
  constexpr std::size_t kMostCells = std::size_t{1} << 26;
  return cspaceNf1_ && !distanceTried_ && trusted_ && space_.rasterised() &&
         space_.grid().levelZeroCount() <= kMostCells;
}

void CertifiedSearch::orderByCSpaceDistance(const ob::PlannerTerminationCondition& ptc) {
  if (!wantsCSpaceDistance()) return;
  distanceTried_ = true;
  auto distance = std::make_unique<CSpaceDistance>(space_, goalLeaf_, ptc);
  if (!distance->complete()) return;
  distance_ = std::move(distance);
  counts_.distanceCells = distance_->cellsReached();
  // Entries are keyed again as push() would key them now, and dropped as it would drop them.
  for (OpenEntry& e : open_) e.potential = keyOf(e.cell);
  open_.erase(std::remove_if(open_.begin(), open_.end(),
                             [](const OpenEntry& e) { return !std::isfinite(e.potential); }),
              open_.end());
  std::make_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
  for (Refused& r : refused_) r.potential = keyOf(r.cell);
  refused_.erase(std::remove_if(refused_.begin(), refused_.end(),
                                [](const Refused& r) { return !std::isfinite(r.potential); }),
                 refused_.end());
  std::make_heap(refused_.begin(), refused_.end(), std::greater<Refused>());
}

bool CertifiedSearch::tryGoal(const CellKey& leaf, bool root) {
  if (leaf != goalLeaf_ && !tree_.touch(leaf, goalLeaf_)) return false;
  setPose(from_, poseOf(leaf, root));
  ++counts_.motionChecks;
  return si_->checkMotion(from_, goalState_);
}

void CertifiedSearch::expand(const CellKey& leaf, bool root) {
  tree_.forEachNeighbour(leaf, [&](const CellKey& n) { push(n, leaf, root); });
}

void CertifiedSearch::tracePath(const CellKey& last, bool lastIsRoot) {
  std::vector<Pose2> reversed{goalPose_};
  CellKey cell = last;
  bool root = lastIsRoot;
  while (!root) {
    reversed.push_back(space_.grid().centre(cell));
    CellKey parent;
    root = !parentOf(cell, parent);
    cell = parent;
  }
  reversed.push_back(startPose_);
  path_.assign(reversed.rbegin(), reversed.rend());
}

bool CertifiedSearch::refineFrontier(const ob::PlannerTerminationCondition& ptc, double below) {
  // The refused leaves nearest the goal (by potential) first, a few per round, so refinement
  // goes deep where the search is stuck instead of wide along the whole boundary.
  constexpr std::size_t kSplitsPerRound = 32;
  std::vector<CellKey> frontier;
  while (!refused_.empty() && frontier.size() < kSplitsPerRound &&
         refused_.front().potential < below) {
    std::pop_heap(refused_.begin(), refused_.end(), std::greater<Refused>());
    const CellKey leaf = refused_.back().cell;
    refused_.pop_back();
    if (leaf.level() >= maxLevel_ || !tree_.isLeaf(leaf) || (flagsOf(leaf) & kReached)) continue;
    if (classOf(leaf) != CellClass::Mixed) continue;
    if (std::find(frontier.begin(), frontier.end(), leaf) == frontier.end())
      frontier.push_back(leaf);
  }
  if (frontier.empty()) return false;
  std::vector<CellKey> children;
  for (const CellKey& leaf : frontier) {
    if (ptc) return true;
    std::array<CellClass, 8> classes;
    for (unsigned c = 0; c < 8; ++c) classes[c] = space_.classify(leaf.child(c));
    tree_.split(leaf, classes);
    ++counts_.splits;
    if (leaf.level() == 0)
      levelZeroFlags_[tree_.slot(leaf)] = 0;
    else
      fine_.erase(leaf);
    counts_.deepestLevel = std::max(counts_.deepestLevel, leaf.level() + 1);
    for (unsigned c = 0; c < 8; ++c) children.push_back(leaf.child(c));
  }
  goalLeaf_ = tree_.leafOf(goalPose_);
  // New leaves are entered from the leaves already reached that touch them.
  for (const CellKey& child : children) {
    if (!tree_.isLeaf(child) || classOf(child) == CellClass::Full) continue;
    tree_.forEachNeighbour(child, [&](const CellKey& n) {
      if (flagsOf(n) & kReached) push(child, n, n == startLeaf_);
    });
  }
  return true;
}

std::optional<SearchAnswer> CertifiedSearch::begin(const ob::State* start, const ob::State* goal,
                                                   const ob::PlannerTerminationCondition& ptc) {
  startPose_ = mamp::poseOf(start);
  goalPose_ = mamp::poseOf(goal);
  goalState_ = goal;
  startLeaf_ = tree_.leafOf(startPose_);
  goalLeaf_ = tree_.leafOf(goalPose_);
  // A valid start or goal inside a FULL cell would contradict the classification's soundness.
  trusted_ =
      space_.levelZeroClass(startLeaf_.x(), startLeaf_.y(), startLeaf_.t()) != CellClass::Full &&
      space_.levelZeroClass(goalLeaf_.x(), goalLeaf_.y(), goalLeaf_.t()) != CellClass::Full;
  if (!trusted_)
    OMPL_ERROR(
        "PotentialField: the valid start or goal lies in a cell classified FULL; proofs "
        "are off for this query");
  if (ptc) return SearchAnswer::TimeLimit;
  return std::nullopt;
}

std::optional<SearchAnswer> CertifiedSearch::tryProof(const ob::PlannerTerminationCondition& ptc) {
  provedOnce_ = true;
  if (!trusted_) return std::nullopt;
  if (!space_.rasterised()) {
    space_.rasterise();
    trusted_ =
        space_.levelZeroClass(startLeaf_.x(), startLeaf_.y(), startLeaf_.t()) != CellClass::Full &&
        space_.levelZeroClass(goalLeaf_.x(), goalLeaf_.y(), goalLeaf_.t()) != CellClass::Full;
    if (!trusted_) {
      OMPL_ERROR(
          "PotentialField: the valid start or goal lies in a cell rasterised FULL; proofs "
          "are off for this query");
      return std::nullopt;
    }
  }
  ++counts_.proofs;
  // Before any split, the C-space NF1's wave from the goal floods the very graph the proof
  // floods (level-0 cells that are not FULL): where it is built, it answers the proof too.
  if (tree_.splitRoots().empty() && wantsCSpaceDistance()) {
    orderByCSpaceDistance(ptc);
    if (distance_) {
      if (distance_->steps(startLeaf_) != CSpaceDistance::kUnreached) return std::nullopt;
      counts_.provedByDistance = true;
      return SearchAnswer::ProvedInfeasible;
    }
    if (ptc) return SearchAnswer::TimeLimit;
  }
  const Connectivity c = passableConnectivity(space_, tree_, startLeaf_, goalLeaf_, ptc);
  if (c == Connectivity::Disconnected) return SearchAnswer::ProvedInfeasible;
  if (c == Connectivity::Interrupted) return SearchAnswer::TimeLimit;
  return std::nullopt;
}

SearchAnswer CertifiedSearch::run(const ob::PlannerTerminationCondition& ptc) {
  flags(startLeaf_) |= kReached | kChecked | kValid;
  if (startLeaf_.level() == 0) reachedLevelZero_.push_back(startLeaf_);
  setParent(startLeaf_, startLeaf_, true);
  counts_.reached = 1;
  ++counts_.expanded;
  ++levelZeroEntered_;
  if (tryGoal(startLeaf_, true)) {
    tracePath(startLeaf_, true);
    return SearchAnswer::Solved;
  }
  expand(startLeaf_, true);

  unsigned nextProofRound = 1;
  std::uint64_t pops = 0;
  for (;;) {
    for (classifyFront(); !open_.empty(); classifyFront()) {
      if ((++pops & 63u) == 0 && ptc) return SearchAnswer::TimeLimit;
      if (budget_ > 0 && counts_.expanded >= budget_) return SearchAnswer::BudgetSpent;
      // A refused leaf closer to the goal than anything open: the search is about to climb out
      // of a well of the potential, so look finer where it was refused, as long as splitting
      // (eight classifications a split) has cost no more than expanding cells of the coarse
      // grid. Counting the coarse cells only keeps a well's walls, which are refused again at
      // every level, from paying for their own refinement. Once the search has grown large,
      // ask whether a path can exist at all.
      // Refining is for when a path may exist: only after the first connectivity test.
      const bool eager = provedOnce_ && !refused_.empty() &&
                         refused_.front().potential < open_.front().potential &&
                         8 * (counts_.splits + 1) <= levelZeroEntered_;
      const bool stalled = proofOnStall_ > 0 && sinceLowered_ >= proofOnStall_;
      if (!provedOnce_ && (counts_.expanded >= proofAfter_ || stalled)) {
        if (const auto answer = tryProof(ptc)) return *answer;
        orderByCSpaceDistance(ptc);
        // Keyed again: the new top is classified before it is taken.
        classifyFront();
        if (open_.empty()) break;
      }
      if (eager && refineFrontier(ptc, open_.front().potential)) {
        ++counts_.rounds;
        continue;
      }
      std::pop_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
      const OpenEntry entry = open_.back();
      open_.pop_back();
      if (!tree_.isLeaf(entry.cell) || (flagsOf(entry.cell) & kReached)) continue;
      if (!centreValid(entry.cell) || !motionValid(entry)) {
        flags(entry.cell) |= kRejected;
        ++counts_.refused;
        if (budget_ > 0 && counts_.refused >= budget_) return SearchAnswer::BudgetSpent;
        flags(entry.cell) &= static_cast<std::uint8_t>(~kQueued);
        if (classOf(entry.cell) == CellClass::Mixed) {
          refused_.push_back({entry.potential, entry.order, entry.cell});
          std::push_heap(refused_.begin(), refused_.end(), std::greater<Refused>());
        }
        continue;
      }
      flags(entry.cell) |= kReached;
      if (entry.potential < lowestExpanded_) {
        lowestExpanded_ = entry.potential;
        sinceLowered_ = 0;
      } else {
        ++sinceLowered_;
      }
      if (entry.cell.level() == 0) reachedLevelZero_.push_back(entry.cell);
      setParent(entry.cell, entry.parent, entry.fromRoot);
      ++counts_.reached;
      ++counts_.expanded;
      if (entry.cell.level() == 0) ++levelZeroEntered_;
      if (tryGoal(entry.cell, false)) {
        tracePath(entry.cell, false);
        return SearchAnswer::Solved;
      }
      expand(entry.cell, false);
    }
    // The open list ran dry: the first time, or with splits since, connectivity may tell.
    if (!provedOnce_ || (counts_.splits > 0 && counts_.rounds + 1 >= nextProofRound)) {
      nextProofRound = 2 * (counts_.rounds + 1);
      if (const auto answer = tryProof(ptc)) return *answer;
      orderByCSpaceDistance(ptc);
    }
    if (ptc) return SearchAnswer::TimeLimit;
    const bool refined = refineFrontier(ptc, std::numeric_limits<double>::infinity());
    ++counts_.rounds;
    if (!refined) {
      // Nothing left to refine: a last look for a proof with every split made.
      if (counts_.splits > 0)
        if (const auto answer = tryProof(ptc)) return *answer;
      return SearchAnswer::DepthLimit;
    }
  }
}

void CertifiedSearch::forEachTreeEdge(
    const std::function<void(const Pose2&, const Pose2&)>& edge) const {
  auto visit = [&](const CellKey& leaf) {
    if (!(flagsOf(leaf) & kReached) || leaf == startLeaf_) return;
    CellKey parent;
    const bool fromCell = parentOf(leaf, parent);
    edge(poseOf(parent, !fromCell), space_.grid().centre(leaf));
  };
  // A split leaf is no longer in the tree (refinement leaves reached leaves whole).
  for (const CellKey& leaf : reachedLevelZero_)
    if (tree_.isLeaf(leaf)) visit(leaf);
  for (const auto& [leaf, state] : fine_)
    if (tree_.isLeaf(leaf)) visit(leaf);
}

}  // namespace mamp::planners
