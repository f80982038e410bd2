// The fallback potential for spaces the planner knows nothing about: the state space's distance
// to the goal. It has local minima behind obstacles, which best-first search fills cell by cell.
#pragma once

#include "mamp/planners/grid_potential.h"

namespace mamp::planners {

class DistancePotential : public GridPotential {
 public:
  std::string name() const override { return "distance"; }
  bool prepare(const StateGrid&, const ompl::base::SpaceInformationPtr& si, CellValidity&,
               const ompl::base::State* goal,
               const ompl::base::PlannerTerminationCondition&) override {
    si_ = si;
    goal_ = goal;
    return true;
  }
  double value(std::size_t, const ompl::base::State* state) const override {
    return si_->distance(state, goal_);
  }

 private:
  ompl::base::SpaceInformationPtr si_;
  const ompl::base::State* goal_ = nullptr;
};

}  // namespace mamp::planners
