// The potential-field planner's proof of infeasibility: are the start and goal leaves connected
// through leaves that are not FULL (26-connected, across levels)? Every collision-free path
// passes through a chain of touching leaves, none of them FULL, so when they are not connected no
// path exists at any resolution. Level-0 cells are flooded a row of bits at a time (x along the
// bits, rows by y and theta); the few split cells are walked leaf by leaf.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include "mamp/planners/cspace/cell_tree.h"

namespace mamp::planners {

enum class Connectivity { Connected, Disconnected, Interrupted };

Connectivity passableConnectivity(const CertifiedCSpace& space, const CellTree& tree,
                                  const CellKey& start, const CellKey& goal,
                                  const ompl::base::PlannerTerminationCondition& ptc);

}  // namespace mamp::planners
