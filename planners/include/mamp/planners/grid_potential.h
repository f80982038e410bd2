// The potential U that orders the potential-field planner's best-first search. One small
// interface, several implementations chosen by the problem (docs/planners.md):
//   WorkspaceNf1Potential  rigid bodies: navigation functions of control points on a bitmap;
//   GridNf1Potential       arms (any space): NF1 distances over the search grid itself;
//   DistancePotential      anything else: distance to the goal.
#pragma once

#include <memory>
#include <string>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "mamp/planners/cell_validity.h"
#include "mamp/planners/state_grid.h"

namespace mamp::planners {

class GridPotential {
 public:
  virtual ~GridPotential() = default;
  virtual std::string name() const = 0;

  /// Precomputes what the query needs. Returns false when `ptc` fired first.
  virtual bool prepare(const StateGrid& grid, const ompl::base::SpaceInformationPtr& si,
                       CellValidity& validity, const ompl::base::State* goal,
                       const ompl::base::PlannerTerminationCondition& ptc) = 0;

  /// U at a cell whose representative state is `state` (lower is closer to the goal). Infinity
  /// means the cell cannot reach the goal at the grid's resolution, and the search drops it (a
  /// potential stopped by the solve's condition may also answer infinity: the search then reports
  /// the time limit).
  virtual double value(std::size_t cell, const ompl::base::State* state) const = 0;
};

using GridPotentialPtr = std::shared_ptr<GridPotential>;

}  // namespace mamp::planners
