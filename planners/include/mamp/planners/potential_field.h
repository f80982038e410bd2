// PotentialField: the best-first potential-field grid planner of Barraquand and Latombe, as used by
// Koga, Lastennet, Latombe and Li (1992) for object and arm paths.
//
//   J. Barraquand and J.-C. Latombe, "Robot Motion Planning: A Distributed Representation
//   Approach", IJRR 10(6), 1991.
//
// The state space is discretised into a grid (StateGrid). A potential U (GridPotential) is
// precomputed from the goal; the search expands cells from the start in order of U and ends with
// a checked connection to the exact goal. Two searches, by what the validity checker tells:
//  - a rigid body in SE(2) (the checker is a RigidBodyWorkspaceProvider): the grid is a certified
//    configuration space (CertifiedCSpace: every cell FULL, EMPTY or MIXED, soundly, after
//    Lozano-Perez's C-obstacle slices and Lengyel et al.'s rasterised C-space). EMPTY cells need no
//    check, MIXED ones are checked, FULL ones are never entered; MIXED cells on the frontier are
//    split (as in Zhu and Latombe's hierarchical decomposition) until a path, a proof or a limit.
//    "Proved infeasible" means start and goal are disconnected through cells that are not FULL:
//    then no path exists at any resolution.
//  - anything else (arm spaces): every cell centre is checked with isValid and every move with
//    checkMotion; values the checker ignores (the wrist) get no axis.
// Otherwise the answer is "not found at this resolution" (status TIMEOUT: the planner's time or
// refinement budget ran out).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/config.h>

#include "mamp/planners/grid_potential.h"
#include "mamp/planners/state_grid.h"

namespace ompl::geometric {
class PathGeometric;
}

namespace mamp::planners {

/// OMPL 1.6 added PlannerStatus::INFEASIBLE; Debian 12's OMPL 1.5.2 lacks it, and there the
/// planner answers ABORT ("no solution for another reason") with provedInfeasible() set.
#if OMPL_VERSION_VALUE >= 1006000
constexpr auto kInfeasibleStatus = ompl::base::PlannerStatus::INFEASIBLE;
#else
constexpr auto kInfeasibleStatus = ompl::base::PlannerStatus::ABORT;
#endif

class CSpaceCache;
class CertifiedCSpace;
class CertifiedSearch;
class CellValidity;
class ClearanceBubbles;
class GridSearch;
enum class SearchAnswer;

/// What the last solve concluded.
enum class PotentialFieldAnswer {
  None,                  // not run, or stopped before it started
  Solved,                // a path, checked by the SpaceInformation
  ProvedInfeasible,      // no path exists (certified space only)
  NotFoundAtResolution,  // neither, within the time or refinement limit
};

class PotentialField : public ompl::base::Planner {
 public:
  explicit PotentialField(const ompl::base::SpaceInformationPtr& si);
  ~PotentialField() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// Forgets the last solve and drops the C-space cache, so that the next solve starts cold.
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Cells per real-vector dimension (SE(2)'s x and y included), 2 to 4096.
  void setPositionCells(unsigned cells);
  unsigned getPositionCells() const { return resolution_.positionCells; }
  /// Cells of an SE(2) space's angle, 4 to 4096.
  void setThetaCells(unsigned cells);
  unsigned getThetaCells() const { return resolution_.thetaCells; }
  /// Cells of every other SO(2) (arm joints), 4 to 4096.
  void setJointCells(unsigned cells);
  unsigned getJointCells() const { return resolution_.jointCells; }
  /// auto | workspace_nf1 | grid_nf1 | distance (see docs/planners.md).
  void setPotentialName(const std::string& name);
  std::string getPotentialName() const { return potentialName_; }
  /// sum | min_eps_max: how the workspace potential combines its control points.
  void setArbitration(const std::string& arbitration);
  std::string getArbitration() const { return arbitration_; }
  void setEpsilon(double epsilon);
  double getEpsilon() const { return epsilon_; }
  /// Cells along the workspace's longer side of the workspace potential's bitmap.
  void setBitmapCells(unsigned cells);
  unsigned getBitmapCells() const { return bitmapCells_; }
  /// `workspace_nf1` only: add the body centre's field on the workspace grown by the body's inner
  /// radius (off: the paper's two control points alone).
  void setCentreField(bool on) { centreField_ = on; }
  bool getCentreField() const { return centreField_; }
  /// Try the straight motion from start to goal before building any potential.
  void setDirectConnection(bool tryIt) { directConnection_ = tryIt; }
  bool getDirectConnection() const { return directConnection_; }
  /// Search a certified C-space when the checker describes a rigid body (else check every cell).
  void setCertified(bool certified) { certified_ = certified; }
  bool getCertified() const { return certified_; }
  /// How many times a cell may be split in two along each axis (0 to 8).
  void setMaxRefinement(unsigned levels);
  unsigned getMaxRefinement() const { return maxRefinement_; }
  /// Cells the certified search expands before it first asks whether a path can exist at all
  /// (rasterising every cell for the proof); the proof also runs whenever the search runs dry.
  void setProofAfter(unsigned expansions) { proofAfter_ = expansions; }
  /// Certified search: the first proof also comes once this many cells in a row have been
  /// expanded without lowering the least potential expanded (the search is filling a well of
  /// the workspace potential, which the C-space NF1 built with the proof gets it out of); 0: off.
  void setProofOnStall(unsigned expansions) { proofOnStall_ = expansions; }
  unsigned getProofOnStall() const { return proofOnStall_; }
  /// Certified search with the built-in workspace potential: a first look at half the resolution
  /// (position, theta and bitmap cells halved, no refinement) for at most this many expansions,
  /// and as many refusals (a cell whose check failed, refused once per cell that offers it). Its
  /// path or proof is the answer (a proof holds at any resolution); else the full grid is
  /// searched. 0: off.
  void setCoarseFirst(unsigned expansions) { coarseFirst_ = expansions; }
  unsigned getCoarseFirst() const { return coarseFirst_; }
  /// `grid_nf1` only: expand this many cells on the state-space distance before building the NF1
  /// (which checks every reachable cell first); 0 builds it at once.
  void setDistanceFirst(unsigned expansions) { distanceFirst_ = expansions; }
  /// Keep the C-space cache on clear() (benchmark warm runs); off, clear() empties it.
  void setKeepCache(bool keep) { keepCache_ = keep; }
  bool getKeepCache() const { return keepCache_; }
  unsigned getDistanceFirst() const { return distanceFirst_; }
  unsigned getProofAfter() const { return proofAfter_; }
  /// Certified search: once a connectivity test has found start and goal connected, order the
  /// rest of the search by the C-space NF1 (steps to the goal through cells that are not FULL)
  /// instead of the workspace potential, whose wells it would otherwise fill cell by cell.
  void setCSpaceNf1(bool on) { cspaceNf1_ = on; }
  bool getCSpaceNf1() const { return cspaceNf1_; }
  /// Grid search, when the checker gives a workspace clearance (arm spaces): one clearance
  /// certifies the cells and the moves inside its free bubble, which then need no check. The
  /// same answers and paths as checking each of them.
  void setClearanceBubbles(bool on) { clearanceBubbles_ = on; }
  bool getClearanceBubbles() const { return clearanceBubbles_; }

  /// Overrides the potential `setup` would choose; it is kept across clear().
  void setPotential(GridPotentialPtr potential) { customPotential_ = std::move(potential); }
  const GridPotentialPtr& potential() const { return potential_; }
  const StateGrid* grid() const { return grid_.get(); }
  /// The cache of C-space layers (CSpaceCache::shared() unless set); null keeps nothing.
  void setCSpaceCache(std::shared_ptr<CSpaceCache> cache) { cache_ = std::move(cache); }

  PotentialFieldAnswer answer() const { return answer_; }
  /// True when the last solve proved that no path exists.
  bool provedInfeasible() const { return answer_ == PotentialFieldAnswer::ProvedInfeasible; }

  /// What the last solve did, for reports and benchmarks. The work is summed over the solve's
  /// searches (the first look's and the full grid's); the tree (reached), the cell classes, the
  /// refinement depth and the C-space NF1 are those of the search that ended the solve.
  struct Counts {
    std::uint64_t expanded = 0;         // cells taken off the open list and entered, every search
    std::uint64_t reached = 0;          // cells the last search entered (its tree's vertices)
    std::uint64_t validityChecks = 0;   // isValid calls and clearances worked out
    std::uint64_t motionChecks = 0;     // checkMotion calls
    std::uint64_t motionsRecalled = 0;  // moves a later search knew from an earlier one's checks
    std::uint64_t freeMoves = 0;        // moves between EMPTY cells needing no check
    std::uint64_t splits = 0;           // cells split (certified space)
    unsigned deepestLevel = 0;          // refinement level reached
    bool certified = false;             // the certified search ran
    bool timeLimit = false;             // stopped by the termination condition
    std::uint64_t fullCells = 0, emptyCells = 0, mixedCells = 0;  // level-0 classes
    unsigned layersBuilt = 0, layersReused = 0;                   // C-space layers
    std::uint64_t cellsClassified = 0;   // cells classified one at a time (not rasterised)
    double cspaceSeconds = 0.0;          // building (or finding) the certified space
    double potentialSeconds = 0.0;       // preparing the potential
    std::uint64_t distanceCells = 0;     // cells the C-space NF1 reached (0: not used)
    bool provedByDistance = false;       // the proof was the C-space NF1's wave missing the start
    std::uint64_t cellsCertified = 0;    // cells valid inside a clearance bubble, unchecked
    std::uint64_t motionsCertified = 0;  // moves free inside clearance bubbles, unchecked
    std::uint64_t refused = 0;           // cells refused by their checks (once per offer)
    std::uint64_t coarseExpanded = 0;    // cells the first look at half resolution expanded
    std::uint64_t coarseRefused = 0;     // ... and refused
    bool coarseAnswered = false;         // its path or proof is the answer
  };
  const Counts& counts() const { return counts_; }
  std::uint64_t expandedCells() const { return counts_.expanded; }
  std::uint64_t reachedCells() const { return counts_.reached; }
  std::uint64_t validityChecks() const { return counts_.validityChecks; }
  std::uint64_t motionChecks() const { return counts_.motionChecks; }
  double potentialSeconds() const { return counts_.potentialSeconds; }

 protected:
  /// The potential `auto` or the configured name stands for here; throws when it cannot work.
  std::string potentialKind() const;
  GridPotentialPtr choosePotential(unsigned bitmapCells) const;
  /// `kept`, built from the configured potential on a bitmap of `bitmapCells` if still empty (the
  /// time it takes is the potential's).
  GridPotentialPtr builtInPotential(GridPotentialPtr& kept, unsigned bitmapCells);
  /// The built-in potential for the configured resolution (or the custom one), built once.
  GridPotentialPtr fullResolutionPotential();
  /// The first look's resolution, when it applies to this space and configuration.
  std::optional<GridResolution> coarseResolution() const;
  std::vector<bool> valuesTheCheckerIgnores() const;
  ompl::base::PlannerStatus solveCertified(const ompl::base::State* start,
                                           const ompl::base::State* goal,
                                           const ompl::base::PlannerTerminationCondition& ptc);
  /// One certified search on `resolution` (its counts added to the solve's).
  SearchAnswer searchCertified(const GridResolution& resolution, const GridPotentialPtr& potential,
                               unsigned maxRefinement, std::uint64_t budget, unsigned proofOnStall,
                               const ompl::base::State* start, const ompl::base::State* goal,
                               const ompl::base::PlannerTerminationCondition& ptc);
  ompl::base::PlannerStatus solveOnGrid(const ompl::base::State* start,
                                        const ompl::base::State* goal,
                                        const ompl::base::PlannerTerminationCondition& ptc);
  void addPath(const std::vector<ompl::base::State*>& states);  // copies them
  void addPath(const std::shared_ptr<ompl::geometric::PathGeometric>& path);
  /// The straight start-goal motion is free: covered by clearance bubbles, or checked.
  bool directlyConnected(const ompl::base::State* start, const ompl::base::State* goal);

  GridResolution resolution_;
  std::string potentialName_{"auto"};
  std::string arbitration_{"sum"};
  double epsilon_{0.1};
  unsigned bitmapCells_{128};
  bool centreField_{true};
  bool directConnection_{true};
  bool certified_{true};
  unsigned maxRefinement_{5};
  unsigned proofAfter_{128};
  unsigned proofOnStall_{32};
  unsigned coarseFirst_{256};
  unsigned distanceFirst_{64};
  bool keepCache_{false};

  GridPotentialPtr customPotential_;
  GridPotentialPtr potential_;  // the one the last search used
  // The certified search's built-in potentials, for the full grid and the first look.
  GridPotentialPtr finePotential_, coarsePotential_;
  std::unique_ptr<StateGrid> grid_;
  std::shared_ptr<CSpaceCache> cache_;
  // The last solve's search and what it searched, kept for getPlannerData.
  std::unique_ptr<CertifiedCSpace> cspace_;
  std::unique_ptr<CertifiedSearch> certifiedSearch_;
  // The last grid solve's clearance bubbles; declared before the two that point into them.
  std::unique_ptr<ClearanceBubbles> bubbles_;
  std::unique_ptr<CellValidity> validity_;
  std::unique_ptr<GridSearch> gridSearch_;
  GridPotentialPtr distanceFirstPotential_;
  PotentialFieldAnswer answer_ = PotentialFieldAnswer::None;
  Counts counts_;
  bool cspaceNf1_{true};
  bool clearanceBubbles_{true};
};

}  // namespace mamp::planners
