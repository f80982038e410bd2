// PotentialField: the best-first potential-field grid planner of Barraquand and Latombe, as used by
// Koga, Lastennet, Latombe and Li (1992) for object and arm paths.
//
//   J. Barraquand and J.-C. Latombe, "Robot Motion Planning: A Distributed Representation
//   Approach", IJRR 10(6), 1991.
//
// The state space is discretised into a grid (StateGrid). A potential U (GridPotential) is
// precomputed from the goal; the search then expands grid cells from the start in order of U,
// checking each neighbour with si_->isValid and si_->checkMotion from its parent, and ends with a
// checked connection to the exact goal. When every reachable cell has been expanded without
// reaching the goal, no solution exists at this resolution: it returns kInfeasibleStatus and
// provedInfeasible() is true.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/config.h>

#include "mamp/planners/grid_potential.h"
#include "mamp/planners/state_grid.h"

namespace mamp::planners {

/// OMPL 1.6 added PlannerStatus::INFEASIBLE; Debian 12's OMPL 1.5.2 lacks it, and there the
/// planner answers ABORT ("no solution for another reason") with provedInfeasible() set.
#if OMPL_VERSION_VALUE >= 1006000
constexpr auto kInfeasibleStatus = ompl::base::PlannerStatus::INFEASIBLE;
#else
constexpr auto kInfeasibleStatus = ompl::base::PlannerStatus::ABORT;
#endif

class PotentialField : public ompl::base::Planner {
 public:
  explicit PotentialField(const ompl::base::SpaceInformationPtr& si);
  ~PotentialField() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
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
  /// Try the straight motion from start to goal before building any potential.
  void setDirectConnection(bool tryIt) { directConnection_ = tryIt; }
  bool getDirectConnection() const { return directConnection_; }

  /// Overrides the potential `setup` would choose; it is kept across clear().
  void setPotential(GridPotentialPtr potential) { customPotential_ = std::move(potential); }
  const GridPotentialPtr& potential() const { return potential_; }
  const StateGrid* grid() const { return grid_.get(); }

  /// True when the last solve expanded every reachable cell without reaching the goal.
  bool provedInfeasible() const { return provedInfeasible_; }
  std::uint64_t expandedCells() const { return expanded_; }
  /// Cells the search reached (its tree's vertices, as getPlannerData lists them).
  std::uint64_t reachedCells() const { return reached_; }
  std::uint64_t validityChecks() const { return validityChecks_; }
  std::uint64_t motionChecks() const { return motionChecks_; }
  /// Seconds spent preparing the potential in the last solve.
  double potentialSeconds() const { return potentialSeconds_; }

 protected:
  /// One entry of the open list: a cell and its potential, ties broken by insertion order.
  struct OpenCell {
    double potential;
    std::uint64_t order;
    std::size_t cell;
    bool operator>(const OpenCell& other) const {
      return potential != other.potential ? potential > other.potential : order > other.order;
    }
  };
  static constexpr std::uint8_t kRootDirection = 0xff;

  GridPotentialPtr choosePotential() const;
  ompl::base::PathPtr tracePath(std::size_t lastCell, const ompl::base::State* start,
                                const ompl::base::State* goal) const;

  GridResolution resolution_;
  std::string potentialName_{"auto"};
  std::string arbitration_{"sum"};
  double epsilon_{0.1};
  unsigned bitmapCells_{256};
  bool directConnection_{true};

  GridPotentialPtr customPotential_;
  GridPotentialPtr potential_;
  std::unique_ptr<StateGrid> grid_;
  std::vector<std::uint8_t> parentDirection_;  // per cell: the step that reached it; 0 = unseen
  std::size_t startCell_ = StateGrid::kNoCell;
  bool provedInfeasible_ = false;
  std::uint64_t expanded_ = 0;
  std::uint64_t reached_ = 0;
  std::uint64_t validityChecks_ = 0;
  std::uint64_t motionChecks_ = 0;
  double potentialSeconds_ = 0.0;
};

}  // namespace mamp::planners
