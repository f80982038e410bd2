#include "mamp/planners/grid_nf1_potential.h"

#include <limits>

namespace mamp::planners {

namespace ob = ompl::base;

bool GridNf1Potential::prepare(const StateGrid& grid, const ob::SpaceInformationPtr&,
                               CellValidity& validity, const ob::State* goal,
                               const ob::PlannerTerminationCondition& ptc) {
  grid_ = &grid;
  validity_ = &validity;
  ptc_ = &ptc;
  stopped_ = false;
  sinceCheck_ = 0;
  values_.assign(grid.cellCount(), kUnreached);
  // The goal cell is seeded even when its centre is invalid: the exact goal state is valid.
  const std::size_t goalCell = grid.cellOf(goal);
  values_[goalCell] = 0;
  frontier_.assign(1, goalCell);
  next_.clear();
  distance_ = 0;
  reached_ = 1;
  return true;
}

bool GridNf1Potential::advanceLayer() const {
  if (frontier_.empty() || stopped_) return false;
  ++distance_;
  next_.clear();
  for (std::size_t cell : frontier_) {
    if (++sinceCheck_ == 4096) {
      sinceCheck_ = 0;
      if ((*ptc_)()) {
        stopped_ = true;
        return false;
      }
    }
    for (unsigned d = 0; d < grid_->directionCount(); ++d) {
      const std::size_t n = grid_->neighbour(cell, d);
      if (n == StateGrid::kNoCell || values_[n] != kUnreached || !validity_->valid(n)) continue;
      values_[n] = distance_;
      next_.push_back(n);
      ++reached_;
    }
  }
  frontier_.swap(next_);
  return true;
}

void GridNf1Potential::completeWave() const {
  while (advanceLayer()) {
  }
}

double GridNf1Potential::value(std::size_t cell, const ob::State*) const {
  while (values_[cell] == kUnreached && advanceLayer()) {
  }
  const std::uint32_t v = values_[cell];
  return v == kUnreached ? std::numeric_limits<double>::infinity() : static_cast<double>(v);
}

}  // namespace mamp::planners
