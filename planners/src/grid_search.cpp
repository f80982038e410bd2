#include "grid_search.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace mamp::planners {

namespace ob = ompl::base;

GridSearch::GridSearch(const ob::SpaceInformationPtr& si, const StateGrid& grid,
                       const GridPotential& potential, CellValidity& validity, MotionMemo* memo,
                       ClearanceBubbles* bubbles)
    : si_(si),
      grid_(grid),
      potential_(potential),
      validity_(validity),
      memo_(memo),
      bubbles_(bubbles) {}

bool GridSearch::motionFree(End from, End to, MotionMemo::Known* known) {
  if (known && *known != MotionMemo::Known::Unknown) {
    ++motionsRecalled_;
    return *known == MotionMemo::Known::Free;
  }
  bool free = true;
  if (bubbles_ && motionSurelyFree(from, to)) {
    ++motionsCertified_;
  } else {
    ++motionChecks_;
    free = si_->checkMotion(from.state, to.state);
  }
  if (known) *known = free ? MotionMemo::Known::Free : MotionMemo::Known::Blocked;
  return free;
}

bool GridSearch::motionSurelyFree(End from, End to) {
  // A move's end that is no centre is the exact start it leaves or the exact goal it enters,
  // whose clearance the bubbles work out once.
  auto end = [this](End e) {
    const double clearance = e.cell == StateGrid::kNoCell ? bubbles_->endClearance(e.state) : 0.0;
    return ClearanceBubbles::End{e.state, e.cell, clearance};
  };
  return bubbles_->motionSurelyFree(end(from), end(to));
}

GridSearch::Answer GridSearch::run(const ob::State* start, const ob::State* goal,
                                   const ob::PlannerTerminationCondition& ptc,
                                   std::uint64_t maxExpansions) {
  // Scratch states start as copies of the start: values the grid leaves out keep its values.
  struct Scratch {
    const ob::SpaceInformationPtr& si;
    ob::State *current, *next;
    std::vector<double*> currentValues, nextValues;
    Scratch(const ob::SpaceInformationPtr& s, const StateGrid& grid, const ob::State* start)
        : si(s),
          current(s->cloneState(start)),
          next(s->cloneState(start)),
          currentValues(grid.valueAddresses(current)),
          nextValues(grid.valueAddresses(next)) {}
    ~Scratch() {
      si->freeState(current);
      si->freeState(next);
    }
  } scratch(si_, grid_, start);

  parentDirection_.assign(grid_.cellCount(), 0);
  const std::size_t goalCell = grid_.cellOf(goal);
  startCell_ = grid_.cellOf(start);
  parentDirection_[startCell_] = kRoot;
  reached_ = 1;

  std::vector<OpenCell> storage;
  storage.reserve(1u << 12);
  std::priority_queue<OpenCell, std::vector<OpenCell>, std::greater<OpenCell>> open(
      std::greater<OpenCell>(), std::move(storage));
  std::uint64_t order = 0;
  open.push({potential_.value(startCell_, start), order++, startCell_, 0});

  // The motion into a cell is checked when the cell comes off the open list, not when it is
  // queued: most queued cells are never expanded, and a check costs a dense sweep of the motion.
  // The order of expansions is the same as checking on queueing (an entry that fails was never
  // expanded), so are the paths; a cell refused from one parent stays open to the next.
  while (!open.empty()) {
    if ((++pops_ & 63u) == 0 && ptc) return Answer::TimeLimit;
    const OpenCell entry = open.top();
    open.pop();
    const std::size_t cell = entry.cell;
    if (entry.direction != 0) {
      if (parentDirection_[cell] != 0) continue;  // reached from an earlier parent
      const std::size_t parent =
          grid_.neighbour(cell, StateGrid::opposite(static_cast<unsigned>(entry.direction - 1u)));
      End from{start, StateGrid::kNoCell};
      if (parent != startCell_) {
        grid_.cellCenter(parent, scratch.currentValues);
        from = {scratch.current, parent};
      }
      grid_.cellCenter(cell, scratch.nextValues);
      if (!motionFree(from, {scratch.next, cell},
                      memo_ ? &memo_->into(cell, entry.direction - 1u) : nullptr))
        continue;
      parentDirection_[cell] = entry.direction;
      ++reached_;
    }
    if (expanded_ == maxExpansions) return Answer::ExpansionLimit;
    ++expanded_;
    End current{start, StateGrid::kNoCell};
    if (cell != startCell_) {
      grid_.cellCenter(cell, scratch.currentValues);
      current = {scratch.current, cell};
    }
    if (grid_.adjacentOrSame(cell, goalCell)) {
      if (motionFree(current, {goal, StateGrid::kNoCell}, memo_ ? &memo_->toGoal(cell) : nullptr)) {
        for (std::size_t c = cell; c != startCell_;
             c = grid_.neighbour(c, StateGrid::opposite(parentDirection_[c] - 1u)))
          pathCells_.push_back(c);
        pathCells_.push_back(startCell_);
        std::reverse(pathCells_.begin(), pathCells_.end());
        return Answer::Solved;
      }
    }
    for (unsigned d = 0; d < grid_.directionCount(); ++d) {
      const std::size_t n = grid_.neighbour(cell, d);
      if (n == StateGrid::kNoCell || parentDirection_[n] != 0 || !validity_.valid(n)) continue;
      grid_.cellCenter(n, scratch.nextValues);
      double u = potential_.value(n, scratch.next);
      // A potential may rule out a cell next to the goal cell (a wavefront only steps along one
      // axis), yet the straight connection to the goal from it may be free: keep such cells.
      if (!std::isfinite(u) && grid_.adjacentOrSame(n, goalCell)) u = 0.0;
      if (std::isfinite(u)) open.push({u, order++, n, static_cast<std::uint8_t>(d + 1)});
    }
  }
  // A potential stopped by the condition reads the cells it did not reach as unreachable, which
  // can empty the open list before the next check here: that is the time limit, not the grid.
  if (ptc) return Answer::TimeLimit;
  return Answer::Exhausted;
}

}  // namespace mamp::planners
