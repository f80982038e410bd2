// NF1 computed directly over the search grid: a breadth-first wavefront from the goal cell through
// valid cells (2d-neighbour steps). Free of local minima by construction, and exact about
// connectivity at the grid's resolution: a cell the wave never reaches cannot reach the goal, so
// the search drops it. The default for arm spaces, where the grid is small (64^2 cells when the
// wrist is ignored).
//
// The wave is lazy: prepare() only seeds it at the goal, and value() advances it, one whole
// distance layer at a time, until the asked cell has its value or the wave has nowhere left to
// go. A breadth-first wave's values are final when assigned, so the values are those of the full
// wave; only the cells farther from the goal than the search ever looks are never checked.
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

  /// Runs the wave to its end (every cell connected to the goal gets its value).
  void completeWave() const;
  /// Cells given a value so far (the whole connected component once the wave is complete).
  std::size_t reachedCells() const { return reached_; }

 private:
  static constexpr std::uint32_t kUnreached = 0xffffffffu;
  /// Gives every cell of the next distance layer its value. False when the wave is over.
  bool advanceLayer() const;

  // The wave's state, advanced by value(): mutable, as the values it reveals were fixed by
  // prepare()'s inputs (the grid, the validity of its cells and the goal).
  const StateGrid* grid_ = nullptr;
  CellValidity* validity_ = nullptr;
  // The solve's condition, checked as the wave goes: once it fires, the wave stops and cells it
  // has not reached read as unreachable (the search then stops on the same condition).
  const ompl::base::PlannerTerminationCondition* ptc_ = nullptr;
  mutable bool stopped_ = false;
  mutable std::size_t sinceCheck_ = 0;
  mutable std::vector<std::uint32_t> values_;
  mutable std::vector<std::size_t> frontier_, next_;
  mutable std::uint32_t distance_ = 0;
  mutable std::size_t reached_ = 0;
};

}  // namespace mamp::planners
