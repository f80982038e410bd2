// The potential-field planner's search when nothing certifies the cells (internal to
// PotentialField): best-first on the potential U over a StateGrid, each neighbour's centre checked
// with the SpaceInformation's isValid and the move to it with checkMotion, as Barraquand and
// Latombe do. Arm spaces use it (their grid leaves the wrist out, which no check depends on).
// Exhausting the grid proves nothing about the continuous problem: it answers "not found at this
// resolution".
#pragma once

#include <cstdint>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "mamp/planners/cell_validity.h"
#include "mamp/planners/grid_potential.h"

namespace mamp::planners {

class GridSearch {
 public:
  enum class Answer { Solved, Exhausted, TimeLimit };

  GridSearch(const ompl::base::SpaceInformationPtr& si, const StateGrid& grid,
             const GridPotential& potential, CellValidity& validity);

  Answer run(const ompl::base::State* start, const ompl::base::State* goal,
             const ompl::base::PlannerTerminationCondition& ptc);

  /// Cells of the path found, start cell first (the path is start, their centres, goal).
  const std::vector<std::size_t>& pathCells() const { return pathCells_; }
  /// Per cell: 0 unseen, kRoot for the start cell, else 1 + the direction that reached it.
  const std::vector<std::uint8_t>& parentDirections() const { return parentDirection_; }
  std::size_t startCell() const { return startCell_; }
  static constexpr std::uint8_t kRoot = 0xff;

  std::uint64_t expanded() const { return expanded_; }
  std::uint64_t reached() const { return reached_; }
  std::uint64_t motionChecks() const { return motionChecks_; }

 private:
  struct OpenCell {
    double potential;
    std::uint64_t order;
    std::size_t cell;
    bool operator>(const OpenCell& other) const {
      return potential != other.potential ? potential > other.potential : order > other.order;
    }
  };

  const ompl::base::SpaceInformationPtr& si_;
  const StateGrid& grid_;
  const GridPotential& potential_;
  CellValidity& validity_;
  std::vector<std::uint8_t> parentDirection_;
  std::vector<std::size_t> pathCells_;
  std::size_t startCell_ = StateGrid::kNoCell;
  std::uint64_t expanded_ = 0, reached_ = 0, motionChecks_ = 0;
};

}  // namespace mamp::planners
