// The planners of an OMPL.app cfg's [planner] section as mamp planners, for `mamp bench
// PROBLEM.cfg`: each instance maps to the mamp registry planner OMPL.app's benchmark program
// allocates for its name (kpiece -> KPIECE1, rrtstar -> RRTstar, ...), with its label and
// parameters; one that cannot be mapped or configured is kept, with the reason, so that the
// report lists it as not run. PotentialField ("pf") is added first.
#pragma once

#include <string>
#include <vector>

#include "import/omplapp_cfg.h"
#include "mamp/planners/planner_spec.h"

namespace mamp::import {

struct MappedPlanner {
  std::string label;           // `name.name`, or the planner's own name; unique
  planners::PlannerSpec spec;  // meaningful when notRun is empty
  std::string notRun;          // why it is listed but not run
};

/// pf, then the cfg's instances in file order.
std::vector<MappedPlanner> mapOmplAppPlanners(const OmplAppProblem& problem);

/// The mamp registry name for an OMPL.app planner name ("kpiece" -> "KPIECE1"), or "" with the
/// reason in `why` when mamp has no such planner.
std::string mampPlannerFor(const std::string& omplAppName, std::string& why);

}  // namespace mamp::import
