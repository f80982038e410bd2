// The potential-field planner's search on a certified SE(2) configuration space (internal to
// PotentialField). Best-first on the potential U over the leaves of a CellTree, 26-connected:
// EMPTY leaves need no collision check (a move between the centres of two touching EMPTY leaves of
// one size stays inside them), MIXED ones are checked with the SpaceInformation when they come off
// the open list, FULL ones are never entered. When the open list runs dry it asks whether the
// start and goal are still connected through leaves that are not FULL: if not, no path exists;
// if so, it splits the MIXED leaves it was refused at (the frontier) and goes on, until it finds
// a path, a proof, or its time or depth limit.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "mamp/core/rigid_body_workspace.h"
#include "mamp/planners/cspace/cell_tree.h"
#include "mamp/planners/cspace/cspace_distance.h"
#include "mamp/planners/cspace/zeroed_bytes.h"
#include "mamp/planners/grid_potential.h"

namespace mamp::planners {

/// DepthLimit: nothing left to refine; BudgetSpent: the search's own budget (below) is spent.
enum class SearchAnswer { Solved, ProvedInfeasible, TimeLimit, DepthLimit, BudgetSpent };

struct SearchCounts {
  std::uint64_t expanded = 0;        // leaves taken off the open list and entered
  std::uint64_t reached = 0;         // leaves entered (the search tree's vertices)
  std::uint64_t validityChecks = 0;  // SpaceInformation::isValid calls on MIXED centres
  std::uint64_t motionChecks = 0;    // SpaceInformation::checkMotion calls
  std::uint64_t freeMoves = 0;       // moves between EMPTY leaves taken without a check
  std::uint64_t refused = 0;         // entries whose centre or move failed (once per offer)
  std::uint64_t splits = 0;          // leaves split into eight
  unsigned rounds = 0;               // refinement rounds
  unsigned proofs = 0;               // connectivity tests run
  unsigned deepestLevel = 0;
  std::uint64_t distanceCells = 0;  // cells the C-space NF1 reached (0: the search never used it)
  bool provedByDistance = false;    // the C-space NF1's wave proved the start out of reach
};

class CertifiedSearch {
 public:
  CertifiedSearch(const ompl::base::SpaceInformationPtr& si, CertifiedCSpace& space,
                  const RigidBodyWorkspaceProvider& body, const GridPotential& potential,
                  unsigned maxLevel, std::uint64_t proofAfter, std::uint64_t proofOnStall,
                  bool cspaceNf1 = true, std::uint64_t budget = 0);
  ~CertifiedSearch();
  CertifiedSearch(const CertifiedSearch&) = delete;
  CertifiedSearch& operator=(const CertifiedSearch&) = delete;

  /// Places start and goal (an answer only if the termination condition already fired).
  std::optional<SearchAnswer> begin(const ompl::base::State* start, const ompl::base::State* goal,
                                    const ompl::base::PlannerTerminationCondition& ptc);
  /// The search, after begin() and once the potential is prepared.
  SearchAnswer run(const ompl::base::PlannerTerminationCondition& ptc);

  /// The poses of the path found (start and goal included).
  const std::vector<Pose2>& path() const { return path_; }
  const SearchCounts& counts() const { return counts_; }
  const CellTree& tree() const { return tree_; }
  const Pose2& startPose() const { return startPose_; }
  /// Calls `edge(from, to)` for every move of the search tree (from the start for its root).
  void forEachTreeEdge(const std::function<void(const Pose2&, const Pose2&)>& edge) const;

 private:
  enum Flag : std::uint8_t {
    kReached = 1,
    kQueued = 2,   // pushed for a move that needs no check: never pushed twice
    kChecked = 4,  // the centre's validity is known
    kValid = 8,
    kRejected = 16,  // refused at least once and not entered
    kValued = 32,    // levelZeroPotential_ holds the cell's potential
  };
  static constexpr std::uint8_t kNoParent = 0, kRootParent = 0xff, kFarParent = 0xfe;
  struct LeafState {
    std::uint8_t flags = 0;
    CellKey parent;
    bool fromRoot = false;
  };
  /// An entry's rank among those of equal potential: not classified yet first (so it is
  /// classified before an equal one is taken), then EMPTY, then MIXED.
  enum Rank : std::uint32_t { kUnclassified = 0, kEmptyRank = 1, kMixedRank = 2 };
  struct OpenEntry {
    double potential;
    std::uint32_t rank;
    std::uint64_t order;
    CellKey cell;
    CellKey parent;
    bool fromRoot;
    bool operator>(const OpenEntry& o) const {
      if (potential != o.potential) return potential > o.potential;
      if (rank != o.rank) return rank > o.rank;
      return order > o.order;
    }
  };

  CellClass classOf(const CellKey& leaf);
  /// The potential, or once the C-space NF1 is built, its cost with the potential breaking ties
  /// (infinite where either rules the cell out).
  double potentialAt(const CellKey& cell);
  /// The potential's value at the cell's centre.
  double potentialValue(const CellKey& cell);
  /// The open list's key of a leaf: its potential, 0 for a leaf ruled out that touches the goal's,
  /// infinite for a leaf the search drops.
  double keyOf(const CellKey& cell);
  /// With the first connectivity test (whose flood its wave is, before any split) or after one
  /// found start and goal connected: the C-space NF1 from the goal, and the open and refused
  /// leaves ordered by it (once per search).
  void orderByCSpaceDistance(const ompl::base::PlannerTerminationCondition& ptc);
  /// Whether orderByCSpaceDistance would build the C-space NF1 now.
  bool wantsCSpaceDistance() const;
  /// Rasterises the space if needed and asks whether start and goal are still connected.
  std::optional<SearchAnswer> tryProof(const ompl::base::PlannerTerminationCondition& ptc);
  std::uint8_t& flags(const CellKey& leaf);
  std::uint8_t flagsOf(const CellKey& leaf) const;
  void setParent(const CellKey& leaf, const CellKey& parent, bool fromRoot);
  bool parentOf(const CellKey& leaf, CellKey& parent) const;  // false for the root
  Pose2 poseOf(const CellKey& leaf, bool root) const;
  bool centreValid(const CellKey& leaf);
  /// The entry's move needs no check (`cellClass` is its cell's).
  bool freeMove(const OpenEntry& entry, CellClass cellClass);
  bool motionValid(const OpenEntry& entry);
  void push(const CellKey& cell, const CellKey& parent, bool fromRoot);
  /// Classifies the entries at the top of the open list until the top one is classified.
  void classifyFront();
  void expand(const CellKey& leaf, bool root);
  bool tryGoal(const CellKey& leaf, bool root);
  /// Splits refused leaves of lowest potential, below `below`; false when none was split.
  bool refineFrontier(const ompl::base::PlannerTerminationCondition& ptc, double below);
  void tracePath(const CellKey& last, bool lastIsRoot);

  const ompl::base::SpaceInformationPtr& si_;
  CertifiedCSpace& space_;
  const RigidBodyWorkspaceProvider& body_;
  const GridPotential& potential_;
  unsigned maxLevel_;
  std::uint64_t proofAfter_;    // a search this large without a path first asks for a proof
  std::uint64_t proofOnStall_;  // ... and one this long without lowering its least potential
  // The search gives up after this many expansions, or this many refusals (a grid too coarse
  // for the passages refuses cell after cell); 0: never.
  std::uint64_t budget_;
  double lowestExpanded_ = std::numeric_limits<double>::infinity();
  std::uint64_t sinceLowered_ = 0;  // expansions since the least potential expanded fell
  bool cspaceNf1_;                  // order by the C-space NF1 once a proof found no answer
  std::unique_ptr<CSpaceDistance> distance_;
  bool distanceTried_ = false;          // built once at most, even when a limit stopped it
  std::uint64_t levelZeroEntered_ = 0;  // level-0 leaves entered: the budget for eager splits
  bool constrained_;
  CellTree tree_;
  ZeroedBytes levelZeroFlags_;
  ZeroedBytes levelZeroParent_;  // direction 0..26 from its parent, or a marker
  // A cell is met from each of its expanded neighbours: its potential is worked out once (not
  // initialised: kValued says which are set). Not on giant grids, whose long searches would
  // touch most of its 8 bytes a cell.
  static constexpr std::size_t kMostValuedCells = std::size_t{1} << 21;
  std::unique_ptr<double[]> levelZeroPotential_;
  std::vector<CellKey> reachedLevelZero_;  // in the order reached: the tree without a grid scan
  std::unordered_map<CellKey, LeafState, CellKeyHash> fine_;        // leaves below level 0
  std::unordered_map<CellKey, LeafState, CellKeyHash> farParents_;  // level-0 leaves, other parents
  std::vector<OpenEntry> open_;  // a binary heap (std::push_heap with greater)
  struct Refused {
    double potential;
    std::uint64_t order;
    CellKey cell;
    bool operator>(const Refused& o) const {
      if (cell.level() != o.cell.level()) return cell.level() > o.cell.level();
      return potential != o.potential ? potential > o.potential : order > o.order;
    }
  };
  // A heap of MIXED leaves refused: the coarsest on top, then the lowest potential. Coarse
  // first, because a well's walls are refused again at every level: refining them deeper
  // before every coarse leaf has had its turn crawls down the walls instead of finding the
  // passage out.
  std::vector<Refused> refused_;
  std::uint64_t order_ = 0;
  Pose2 startPose_, goalPose_;
  CellKey startLeaf_, goalLeaf_;
  bool trusted_ = true;      // the start and goal leaves are not FULL, as soundness demands
  bool provedOnce_ = false;  // the first connectivity test ran
  ompl::base::State *from_, *to_, *probe_;
  const ompl::base::State* goalState_ = nullptr;
  std::vector<Pose2> path_;
  SearchCounts counts_;
};

}  // namespace mamp::planners
