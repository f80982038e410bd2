// The planner registry: every planner mamp can run, by name, the paper's PotentialField ("pf")
// beside OMPL's geometric planners, all constructed on the same SpaceInformation. Planners from
// plugins (mamp/plugin.h) and from the program itself (registerPlanner) join the built-in ones
// and are then usable everywhere a built-in one is. So are potentials for pf's `potential` key.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "mamp/planners/grid_potential.h"
#include "mamp/planners/planner_spec.h"

namespace mamp::planners {

struct PlannerEntry {
  std::string name;         // registry key, e.g. "RRTConnect"; "pf" for PotentialField
  std::string description;  // one line
  bool anytime =
      false;  // keeps improving until the time limit unless told to stop at first solution
  std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)> make;
};

/// Makes a potential for one planner on `si`; pf calls prepare() on it before each search.
using PotentialFactory = std::function<GridPotentialPtr(const ompl::base::SpaceInformationPtr& si)>;

/// A potential that pf's `potential` parameter can name, beside its own auto, workspace_nf1,
/// grid_nf1 and distance.
struct PotentialEntry {
  std::string name;
  std::string description;
  PotentialFactory make;  // empty for pf's own potentials
};

/// Where a planner or potential comes from.
struct Origin {
  enum class Kind { BuiltIn, Program, Plugin };
  Kind kind = Kind::Program;
  std::string plugin;  // the plugin's path, for Kind::Plugin

  static Origin builtIn() { return {Kind::BuiltIn, {}}; }
  static Origin program() { return {Kind::Program, {}}; }
  static Origin fromPlugin(std::string path) { return {Kind::Plugin, std::move(path)}; }
  /// "built in", "registered by this program" or "plugin /path/libx.so".
  std::string describe() const;
  /// The place an error about it names: the plugin's path, else "mamp" or "registerPlanner".
  std::string place() const;
};

/// Every planner, the built-in ones first, then the registered ones in registration order.
std::vector<PlannerEntry> plannerEntries();

/// The entry for `name` (exact, or case-insensitive, "PotentialField" for "pf"), or nullptr. The
/// entry stays where it is for the life of the program.
const PlannerEntry* findPlanner(const std::string& name);

/// Where the planner `name` comes from (findPlanner's matching); Program when there is none.
Origin plannerOrigin(const std::string& name);

/// Adds a planner defined by the program or a plugin. Its name must be new, also ignoring case
/// (and not "PotentialField"), made of letters, digits, '_', '-' and '.', and it needs a factory;
/// otherwise an InputError at `origin.place()` names the planner already there and its origin.
/// Register before planning starts.
void registerPlanner(PlannerEntry entry, const Origin& origin = Origin::program());

/// The same for a potential; pf's own potential names are taken.
void registerPotential(PotentialEntry entry, const Origin& origin = Origin::program());

/// pf's own potentials, then the registered ones.
std::vector<PotentialEntry> potentialEntries();
/// A registered potential (not one of pf's own), or nullptr.
const PotentialEntry* findPotential(const std::string& name);
Origin potentialOrigin(const std::string& name);

/// Why `name` cannot be registered as a planner (or a potential), or "" when it can: malformed,
/// or taken ("planner 'RRT' is built in", "... is already registered by plugin /x/liba.so").
std::string plannerNameProblem(const std::string& name);
std::string potentialNameProblem(const std::string& name);

/// Constructs the planner and applies its parameters through OMPL's ParamSet. An unknown planner
/// or parameter, or a value the planner refuses, is an InputError at the spec's place that lists
/// the valid names. A factory that throws or returns nothing is an InputError naming the planner
/// and its origin. Planners that are not built in come wrapped so that an exception from their
/// setup(), solve(), clear() or getPlannerData() names them too (see guarded_planner.h).
ompl::base::PlannerPtr createPlanner(const PlannerSpec& spec,
                                     const ompl::base::SpaceInformationPtr& si);

/// Checks a spec without a real problem (constructs it on a small stand-in space).
void validatePlannerSpec(const PlannerSpec& spec);

}  // namespace mamp::planners
