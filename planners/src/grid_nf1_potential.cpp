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
  goalCell_ = grid.cellOf(goal);
  started_ = false;
  stopped_ = false;
  return true;
}

void GridNf1Potential::start(std::size_t target) const {
  started_ = true;
  target_ = target;
  g_.assign(grid_->cellCount(), kUnreached);
  closed_.assign(grid_->cellCount(), false);
  open_ = {};
  closedCount_ = 0;
  sinceCheck_ = 0;
  // The goal cell is seeded even when its centre is invalid: the exact goal state is valid.
  g_[goalCell_] = 0;
  open_.push({grid_->stepsBetween(goalCell_, target_), 0, goalCell_});
}

bool GridNf1Potential::closeNext() const {
  while (!open_.empty() && !stopped_) {
    const Open top = open_.top();
    open_.pop();
    if (closed_[top.cell] || top.g != g_[top.cell]) continue;  // a stale entry
    if (++sinceCheck_ == 4096) {
      sinceCheck_ = 0;
      if ((*ptc_)()) {
        stopped_ = true;
        return false;
      }
    }
    closed_[top.cell] = true;
    ++closedCount_;
    const std::uint32_t g = top.g + 1;
    for (unsigned d = 0; d < grid_->directionCount(); ++d) {
      const std::size_t n = grid_->neighbour(top.cell, d);
      if (n == StateGrid::kNoCell || closed_[n] || g >= g_[n] || !validity_->valid(n)) continue;
      g_[n] = g;
      open_.push({g + grid_->stepsBetween(n, target_), g, n});
    }
    return true;
  }
  return false;
}

void GridNf1Potential::completeWave() const {
  if (!started_) start(goalCell_);
  while (closeNext()) {
  }
}

double GridNf1Potential::value(std::size_t cell, const ob::State*) const {
  if (!started_) start(cell);
  while (!closed_[cell] && closeNext()) {
  }
  return closed_[cell] ? static_cast<double>(g_[cell]) : std::numeric_limits<double>::infinity();
}

}  // namespace mamp::planners
