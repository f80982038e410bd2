// The planners and potentials that come with mamp (internal to the registry).
#pragma once

#include <vector>

#include "mamp/planners/planner_registry.h"

namespace mamp::planners {

/// pf and OMPL's geometric planners, in the order `mamp planners` lists them.
std::vector<PlannerEntry> builtInPlanners();

/// pf's own potentials (no factory: pf builds them itself).
std::vector<PotentialEntry> builtInPotentials();

}  // namespace mamp::planners
