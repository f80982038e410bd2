// NF1 computed directly over the search grid: each cell's distance in neighbour steps to the goal
// cell through valid cells (2d-neighbour steps). Free of local minima by construction, and exact
// about connectivity at the grid's resolution: a cell the goal cannot reach gets no value, so the
// search drops it. The default for arm spaces (64^2 cells when the wrist is ignored).
//
// The distances are worked out lazily, as the search asks for them: a reverse resumable A*
// (Silver, "Cooperative pathfinding", 2005) from the goal cell towards the first cell asked (the
// search's start), with the obstacle-free step count as its consistent heuristic. A cell's
// distance is final when the reverse search closes it, so every value is that of the full
// breadth-first wavefront, in any order of asking; only cells the search never needs are never
// checked. Where the way is open this checks a corridor of cells instead of the whole grid.
#pragma once

#include <cstdint>
#include <optional>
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

  /// Works out every distance (every cell connected to the goal is closed).
  void completeWave() const;
  /// Cells whose distance is known so far.
  std::size_t reachedCells() const { return closedCount_; }
  /// Seconds spent working distances out since prepare() (inside the search's calls to value()).
  double workSeconds() const { return workSeconds_; }

 private:
  static constexpr std::uint32_t kUnreached = 0xffffffffu;
  struct Open {
    std::uint32_t g;
    std::size_t cell;
  };
  /// Aims the reverse search at `target` (its heuristic's cell) and seeds it at the goal.
  void start(std::size_t target) const;
  void push(std::uint32_t f, std::uint32_t g, std::size_t cell) const;
  /// Closes one more cell. False when nothing is left open or the condition fired.
  bool closeNext() const;

  // The reverse search's state, advanced by value(): mutable, as the distances it reveals were
  // fixed by prepare()'s inputs (the grid, the validity of its cells and the goal). The grid and
  // the CellValidity must outlive the asking: the planner's do, until its next solve or clear().
  const StateGrid* grid_ = nullptr;
  CellValidity* validity_ = nullptr;
  // The solve's condition (a copy: a cheap handle), checked as the search goes: once it fires, the
  // search stops and cells it has not closed read as unreachable, and the grid search reports
  // the time limit.
  std::optional<ompl::base::PlannerTerminationCondition> ptc_;
  std::size_t goalCell_ = 0;
  mutable bool started_ = false;
  mutable bool stopped_ = false;
  mutable std::size_t target_ = 0;
  mutable std::vector<std::uint32_t> g_;  // best known steps from the goal
  mutable std::vector<std::uint8_t> closed_;
  // Open cells by f = g + heuristic. The heuristic is consistent, so f never falls along the
  // reverse search: the lowest bucket only moves up, and a bucket costs a push and a pop where a
  // heap costs a climb through its levels. Within a bucket the last pushed goes first, which
  // leans towards deeper cells as the heap's tie-break on larger g did; the distances are final
  // when closed in any order.
  mutable std::vector<std::vector<Open>> buckets_;
  mutable std::size_t lowestBucket_ = 0;
  mutable std::size_t closedCount_ = 0;
  mutable std::size_t sinceCheck_ = 0;
  mutable double workSeconds_ = 0.0;
};

}  // namespace mamp::planners
