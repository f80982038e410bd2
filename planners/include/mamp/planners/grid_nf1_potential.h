// NF1 computed directly over the search grid: a breadth-first wavefront from the goal cell through
// valid cells (2d-neighbour steps). Free of local minima by construction, and exact about
// connectivity at the grid's resolution: a cell the wave never reaches cannot reach the goal, so
// the search drops it. The default for arm spaces, where the grid is small (64^3 cells).
#pragma once

#include <cstdint>
#include <vector>

#include "mamp/planners/grid_potential.h"

namespace mamp::planners {

class GridNf1Potential : public GridPotential {
 public:
  std::string name() const override { return "grid_nf1"; }
  bool prepare(const StateGrid& grid, const ompl::base::SpaceInformationPtr& si,
               CellValidity& validity, const ompl::base::State* goal,
               const ompl::base::PlannerTerminationCondition& ptc) override;
  double value(std::size_t cell, const ompl::base::State* state) const override;

  std::size_t reachedCells() const { return reached_; }

 private:
  static constexpr std::uint32_t kUnreached = 0xffffffffu;
  std::vector<std::uint32_t> values_;
  std::size_t reached_ = 0;
};

}  // namespace mamp::planners
