// The potential-field planner's search when nothing certifies the cells (internal to
// PotentialField): best-first on the potential U over a StateGrid, each neighbour's centre checked
// with the SpaceInformation's isValid and the move to it with checkMotion, as Barraquand and
// Latombe do. Arm spaces use it (their grid leaves the wrist out, which no check depends on).
// Exhausting the grid proves nothing about the continuous problem: it answers "not found at this
// resolution".
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "clearance_bubbles.h"
#include "mamp/planners/cell_validity.h"
#include "mamp/planners/grid_potential.h"

namespace mamp::planners {

/// What the moves of one query's searches are known to be, so that a second search on the same
/// grid (the NF1 search after distance_first gave up) does not sweep them again. A move is named
/// by the cell it enters and the step that enters it: its parent, and so its start (a cell centre,
/// or the exact start for the start cell), follow from those. The last slot of a cell is its move
/// to the exact goal.
class MotionMemo {
 public:
  enum class Known : std::uint8_t { Unknown, Free, Blocked };
  MotionMemo(std::size_t cells, unsigned directions)
      : slots_(directions + 1u), known_(cells * slots_, Known::Unknown) {}
  Known& into(std::size_t cell, unsigned direction) { return known_[cell * slots_ + direction]; }
  Known& toGoal(std::size_t cell) { return known_[cell * slots_ + slots_ - 1u]; }

 private:
  std::size_t slots_;
  std::vector<Known> known_;
};

class GridSearch {
 public:
  enum class Answer { Solved, Exhausted, TimeLimit, ExpansionLimit };

  /// `memo`, if given, must outlive the search and belong to the same grid, start and goal;
  /// `bubbles`, if given, must outlive it too: moves inside them are not checked.
  GridSearch(const ompl::base::SpaceInformationPtr& si, const StateGrid& grid,
             const GridPotential& potential, CellValidity& validity, MotionMemo* memo = nullptr,
             ClearanceBubbles* bubbles = nullptr);

  /// Gives up with ExpansionLimit after `maxExpansions` cells.
  Answer run(const ompl::base::State* start, const ompl::base::State* goal,
             const ompl::base::PlannerTerminationCondition& ptc,
             std::uint64_t maxExpansions = std::numeric_limits<std::uint64_t>::max());

  /// Cells of the path found, start cell first (the path is start, their centres, goal).
  const std::vector<std::size_t>& pathCells() const { return pathCells_; }
  /// Per cell: 0 unseen, kRoot for the start cell, else 1 + the direction that reached it.
  const std::vector<std::uint8_t>& parentDirections() const { return parentDirection_; }
  std::size_t startCell() const { return startCell_; }
  static constexpr std::uint8_t kRoot = 0xff;

  std::uint64_t expanded() const { return expanded_; }
  std::uint64_t reached() const { return reached_; }
  std::uint64_t motionChecks() const { return motionChecks_; }
  /// Moves the memo already knew (not checked again).
  std::uint64_t motionsRecalled() const { return motionsRecalled_; }
  /// Moves inside clearance bubbles (not checked).
  std::uint64_t motionsCertified() const { return motionsCertified_; }

 private:
  /// One end of a move: a cell's centre, or the exact start or goal (cell kNoCell).
  struct End {
    const ompl::base::State* state;
    std::size_t cell;
  };
  /// checkMotion through the memo (`known` is its slot for this move, or nullptr) and the
  /// bubbles.
  bool motionFree(End from, End to, MotionMemo::Known* known);
  bool motionSurelyFree(End from, End to);

  struct OpenCell {
    double potential;
    std::uint64_t order;
    std::size_t cell;
    std::uint8_t direction;  // 1 + the step from the parent that queued it (0: the start)
    bool operator>(const OpenCell& other) const {
      return potential != other.potential ? potential > other.potential : order > other.order;
    }
  };

  const ompl::base::SpaceInformationPtr& si_;
  const StateGrid& grid_;
  const GridPotential& potential_;
  CellValidity& validity_;
  MotionMemo* memo_;
  ClearanceBubbles* bubbles_;
  std::vector<std::uint8_t> parentDirection_;
  std::vector<std::size_t> pathCells_;
  std::size_t startCell_ = StateGrid::kNoCell;
  std::uint64_t expanded_ = 0, reached_ = 0, motionChecks_ = 0, motionsRecalled_ = 0,
                motionsCertified_ = 0, pops_ = 0;
};

}  // namespace mamp::planners
