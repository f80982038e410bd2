// Writing a mamp plugin: a shared library that adds planners (and potentials for pf) to the
// mamp program without touching mamp. docs/plugins.md walks through one from an empty folder.
//
//   #include <mamp/plugin.h>
//
//   MAMP_PLUGIN(registry) {
//     registry.addPlanner({"astar", "Weighted A* on the state grid", false,
//                          [](const ompl::base::SpaceInformationPtr& si) {
//                            return std::make_shared<WeightedAstar>(si);
//                          }});
//   }
//
// Build it with mamp_add_plugin(NAME SOURCES ...) from find_package(mamp), and load it with
// `--plugin PATH`, a configuration's `plugins: [PATH]` or the MAMP_PLUGIN_PATH folders. The
// loader checks the API version first: a plugin is only loaded by the mamp it was built for.
// After loading, its planners are used everywhere a built-in planner is, under their names.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mamp/planners/planner_registry.h"

/// Raised whenever this header, PluginRegistry or the classes a plugin receives change in a way
/// that a plugin built against the old ones would break (docs/plugins.md lists the versions).
#define MAMP_PLUGIN_API_VERSION 2

namespace mamp {

/// What a plugin hands to mamp from its mamp_register_plugin(). The loader registers all of it
/// once the function returns, or none of it when a name is taken.
class PluginRegistry {
 public:
  /// A planner under entry.name; entry.make constructs it on a SpaceInformation.
  void addPlanner(planners::PlannerEntry entry) { planners_.push_back(std::move(entry)); }

  /// A potential that pf's `potential` parameter can then name; the factory makes one per
  /// planner (a mamp::planners::GridPotential).
  void addPotential(std::string name, std::string description, planners::PotentialFactory factory) {
    potentials_.push_back({std::move(name), std::move(description), std::move(factory)});
  }

  const std::vector<planners::PlannerEntry>& planners() const { return planners_; }
  const std::vector<planners::PotentialEntry>& potentials() const { return potentials_; }

 private:
  std::vector<planners::PlannerEntry> planners_;
  std::vector<planners::PotentialEntry> potentials_;
};

}  // namespace mamp

/// The entry points stay visible when the plugin hides its other symbols.
#define MAMP_PLUGIN_EXPORT __attribute__((visibility("default")))

/// Defines a plugin's two entry points. The block after it is the body of the second:
///   MAMP_PLUGIN(registry) { registry.addPlanner(entry); }
#define MAMP_PLUGIN(registry)                                   \
  extern "C" MAMP_PLUGIN_EXPORT int mamp_plugin_api_version() { \
    return MAMP_PLUGIN_API_VERSION;                             \
  }                                                             \
  extern "C" MAMP_PLUGIN_EXPORT void mamp_register_plugin(::mamp::PluginRegistry& registry)
