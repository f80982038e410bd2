// The NF1 of a certified configuration space (Latombe's NF1, on the C-space grid instead of the
// workspace): for every level-0 cell that is not FULL, the cost of the cheapest 26-connected walk
// (theta wrapping) from it to the goal's cell through cells that are not FULL, a step into an
// EMPTY cell costing 1 and into a MIXED one 2. It has no local minima apart from MIXED cells that
// turn out blocked, which is what the certified search needs once a well of its workspace
// potential has trapped it. The dearer MIXED steps keep it off the obstacle boundaries, where
// those cells are: a walk through k MIXED cells loses to an EMPTY one up to k steps longer.
#pragma once

#include <cstdint>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "mamp/planners/cspace/certified_cspace.h"

namespace mamp::planners {

class CSpaceDistance {
 public:
  static constexpr std::uint16_t kUnreached = 0xffff;

  /// The wave from `goal` (a level-0 cell) over the rasterised `space`; `complete()` is false
  /// when `ptc` stopped it or a cell costs 65534 or more.
  CSpaceDistance(const CertifiedCSpace& space, const CellKey& goal,
                 const ompl::base::PlannerTerminationCondition& ptc);

  bool complete() const { return complete_; }
  /// The cost to the goal from the level-0 cell holding `cell`, or kUnreached.
  std::uint16_t steps(const CellKey& cell) const {
    const CellKey r = cell.root();
    return steps_[(std::size_t{r.t()} * ny_ + r.y()) * nx_ + r.x()];
  }
  std::uint64_t cellsReached() const { return reached_; }

 private:
  std::uint32_t nx_, ny_, nt_;
  std::vector<std::uint16_t> steps_;  // [theta][y][x], 2 bytes a cell
  std::uint64_t reached_ = 0;
  bool complete_ = false;
};

}  // namespace mamp::planners
