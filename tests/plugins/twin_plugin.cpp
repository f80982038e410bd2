// Built twice (libmamp_test_twin_a.so, libmamp_test_twin_b.so): two plugins adding the same
// planner name, which mamp must refuse naming both.
#include <memory>

#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <mamp/plugin.h>

MAMP_PLUGIN(registry) {
  registry.addPlanner({"twin", "RRTConnect under another name (test plugin)", false,
                       [](const ompl::base::SpaceInformationPtr& si) {
                         return std::make_shared<ompl::geometric::RRTConnect>(si);
                       }});
}
