// A test plugin adding a planner under a built-in planner's name (in another case).
#include <memory>

#include <ompl/geometric/planners/rrt/RRT.h>

#include <mamp/plugin.h>

MAMP_PLUGIN(registry) {
  registry.addPlanner({"rrtconnect", "RRT pretending to be RRTConnect (test plugin)", false,
                       [](const ompl::base::SpaceInformationPtr& si) {
                         return std::make_shared<ompl::geometric::RRT>(si);
                       }});
}
