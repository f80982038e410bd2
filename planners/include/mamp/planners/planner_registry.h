// The planner registry: every planner mamp can run, by name, the paper's PotentialField ("pf")
// beside OMPL's geometric planners, all constructed on the same SpaceInformation.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "mamp/planners/planner_spec.h"

namespace mamp::planners {

struct PlannerEntry {
  std::string name;         // registry key, e.g. "RRTConnect"; "pf" for PotentialField
  std::string description;  // one line
  bool anytime =
      false;  // keeps improving until the time limit unless told to stop at first solution
  std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)> make;
};

const std::vector<PlannerEntry>& plannerEntries();

/// The entry for `name` (exact, or case-insensitive, "PotentialField" for "pf"), or nullptr.
const PlannerEntry* findPlanner(const std::string& name);

/// Constructs the planner and applies its parameters through OMPL's ParamSet. An unknown planner
/// or parameter, or a value the planner refuses, is an InputError at the spec's place that lists
/// the valid names.
ompl::base::PlannerPtr createPlanner(const PlannerSpec& spec,
                                     const ompl::base::SpaceInformationPtr& si);

/// Checks a spec without a real problem (constructs it on a small stand-in space).
void validatePlannerSpec(const PlannerSpec& spec);

}  // namespace mamp::planners
