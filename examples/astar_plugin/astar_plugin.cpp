// The plugin: registers WeightedAstar under the name "astar". Load it into mamp with
// `--plugin libmamp_astar.so` (docs/plugins.md).
#include <memory>

#include <mamp/plugin.h>

#include "weighted_astar.h"

MAMP_PLUGIN(registry) {
  registry.addPlanner({"astar",
                       "Weighted A* on pf's state grid with a plain distance heuristic (example "
                       "plugin)",
                       false, [](const ompl::base::SpaceInformationPtr& si) {
                         return std::make_shared<mamp_examples::WeightedAstar>(si);
                       }});
}
