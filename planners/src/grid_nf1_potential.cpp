#include "mamp/planners/grid_nf1_potential.h"

#include <limits>

namespace mamp::planners {

namespace ob = ompl::base;

bool GridNf1Potential::prepare(const StateGrid& grid, const ob::SpaceInformationPtr&,
                               CellValidity& validity, const ob::State* goal,
                               const ob::PlannerTerminationCondition& ptc) {
  values_.assign(grid.cellCount(), kUnreached);
  const std::size_t goalCell = grid.cellOf(goal);
  // The goal cell is seeded even when its centre is invalid: the exact goal state is valid.
  std::vector<std::size_t> frontier{goalCell}, next;
  values_[goalCell] = 0;
  reached_ = 1;
  std::size_t sinceCheck = 0;
  for (std::uint32_t distance = 1; !frontier.empty(); ++distance) {
    next.clear();
    for (std::size_t cell : frontier) {
      if (++sinceCheck == 4096) {
        sinceCheck = 0;
        if (ptc) return false;
      }
      for (unsigned d = 0; d < grid.directionCount(); ++d) {
        const std::size_t n = grid.neighbour(cell, d);
        if (n == StateGrid::kNoCell || values_[n] != kUnreached || !validity.valid(n)) continue;
        values_[n] = distance;
        next.push_back(n);
        ++reached_;
      }
    }
    frontier.swap(next);
  }
  return true;
}

double GridNf1Potential::value(std::size_t cell, const ob::State*) const {
  const std::uint32_t v = values_[cell];
  return v == kUnreached ? std::numeric_limits<double>::infinity() : static_cast<double>(v);
}

}  // namespace mamp::planners
