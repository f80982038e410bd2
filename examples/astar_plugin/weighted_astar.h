// WeightedAstar: weighted A* over the same StateGrid that mamp's PotentialField ("pf") searches,
// ordered by f = g + weight * h, where g is the path length so far and h the plain distance to
// the goal in the state space (no workspace potential). Every expansion is checked with the
// SpaceInformation: each neighbour cell's centre with isValid (once per cell, through
// CellValidity) and each step with checkMotion, so the path it returns is valid by construction.
// A researcher's baseline for pf: same grid, same checks, a textbook heuristic instead of NF1.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/Planner.h>

#include <mamp/planners/state_grid.h>

namespace mamp_examples {

class WeightedAstar : public ompl::base::Planner {
 public:
  explicit WeightedAstar(const ompl::base::SpaceInformationPtr& si);
  ~WeightedAstar() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// 1 is plain A* (shortest path on the grid); larger is greedier and expands fewer cells.
  void setWeight(double weight);
  double getWeight() const { return weight_; }
  void setPositionCells(unsigned cells) { resolution_.positionCells = cells; }
  unsigned getPositionCells() const { return resolution_.positionCells; }
  void setThetaCells(unsigned cells) { resolution_.thetaCells = cells; }
  unsigned getThetaCells() const { return resolution_.thetaCells; }
  void setJointCells(unsigned cells) { resolution_.jointCells = cells; }
  unsigned getJointCells() const { return resolution_.jointCells; }

  std::uint64_t expandedCells() const { return expanded_; }

 private:
  void freePath();

  mamp::planners::GridResolution resolution_;
  double weight_ = 1.5;
  std::unique_ptr<mamp::planners::StateGrid> grid_;
  std::uint64_t expanded_ = 0;
  std::vector<ompl::base::State*> path_;  // the last solution, for getPlannerData
};

}  // namespace mamp_examples
