#include "mamp/planners/grid_nf1_potential.h"

#include <algorithm>
#include <limits>

#include "mamp/core/timing.h"

namespace mamp::planners {

namespace ob = ompl::base;

bool GridNf1Potential::prepare(const StateGrid& grid, const ob::SpaceInformationPtr&,
                               CellValidity& validity, const ob::State* goal,
                               const ob::PlannerTerminationCondition& ptc) {
  grid_ = &grid;
  validity_ = &validity;
  ptc_.emplace(ptc);
  goalCell_ = grid.cellOf(goal);
  started_ = false;
  stopped_ = false;
  closedCount_ = 0;
  workSeconds_ = 0.0;
  return true;
}

void GridNf1Potential::start(std::size_t target) const {
  started_ = true;
  target_ = target;
  g_.assign(grid_->cellCount(), kUnreached);
  closed_.assign(grid_->cellCount(), 0);
  for (auto& bucket : buckets_) bucket.clear();
  lowestBucket_ = 0;
  closedCount_ = 0;
  sinceCheck_ = 0;
  // The goal cell is seeded even when its centre is invalid: the exact goal state is valid.
  g_[goalCell_] = 0;
  push(grid_->stepsBetween(goalCell_, target_), 0, goalCell_);
}

void GridNf1Potential::push(std::uint32_t f, std::uint32_t g, std::size_t cell) const {
  if (f >= buckets_.size()) buckets_.resize(f + 1u);
  buckets_[f].push_back({g, cell});
  lowestBucket_ = std::min<std::size_t>(lowestBucket_, f);  // only for a heuristic not consistent
}

bool GridNf1Potential::closeNext() const {
  while (!stopped_) {
    while (lowestBucket_ < buckets_.size() && buckets_[lowestBucket_].empty()) ++lowestBucket_;
    if (lowestBucket_ == buckets_.size()) return false;
    if (++sinceCheck_ == 4096) {
      sinceCheck_ = 0;
      if ((*ptc_)()) {
        stopped_ = true;
        return false;
      }
    }
    const Open top = buckets_[lowestBucket_].back();
    buckets_[lowestBucket_].pop_back();
    if (closed_[top.cell] || top.g != g_[top.cell]) continue;  // a stale entry
    closed_[top.cell] = 1;
    ++closedCount_;
    const std::uint32_t g = top.g + 1;
    for (unsigned d = 0; d < grid_->directionCount(); ++d) {
      const std::size_t n = grid_->neighbour(top.cell, d);
      if (n == StateGrid::kNoCell || closed_[n] || g >= g_[n] || !validity_->valid(n)) continue;
      g_[n] = g;
      push(g + grid_->stepsBetween(n, target_), g, n);
    }
    return true;
  }
  return false;
}

void GridNf1Potential::completeWave() const {
  if (!started_) start(goalCell_);
  const auto began = Clock::now();
  while (closeNext()) {
  }
  workSeconds_ += secondsSince(began);
}

double GridNf1Potential::value(std::size_t cell, const ob::State*) const {
  constexpr double kNoValue = std::numeric_limits<double>::infinity();
  // A cell with an invalid centre never gets a distance (the goal's excepted): no search for it.
  if (cell != goalCell_ && !validity_->valid(cell)) return kNoValue;
  if (!started_) start(cell);
  if (!closed_[cell]) {
    const auto began = Clock::now();
    while (!closed_[cell] && closeNext()) {
    }
    workSeconds_ += secondsSince(began);
  }
  return closed_[cell] ? static_cast<double>(g_[cell]) : kNoValue;
}

}  // namespace mamp::planners
