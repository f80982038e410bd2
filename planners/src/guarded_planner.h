// GuardedPlanner: a planner that is not built in (a plugin's, or one the program registered) as
// the rest of mamp sees it. It forwards everything to the planner inside and turns any exception
// that planner throws into one naming the planner and where it comes from, so that someone
// else's bug is reported instead of ending the program (OMPL's benchmark threads, for one, end it
// on anything but a std::runtime_error).
//   solve(), clear(), getPlannerData(): an InputError at the origin's place (exit code 2);
//   setup(): an ompl::Exception, OMPL's way of saying a planner cannot plan on a space, so that
//            callers report it as they report a built-in planner refusing a space.
#pragma once

#include <string>

#include "mamp/planners/forwarding_planner.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::planners {

class GuardedPlanner : public ForwardingPlanner {
 public:
  GuardedPlanner(ompl::base::PlannerPtr inner, std::string registryName, Origin origin);

  void setup() override;

 private:
  /// An exception from `call` becomes an InputError naming the planner.
  void forward(const char* what, const std::function<void()>& call) const override;

  std::string registryName_;
  Origin origin_;
};

}  // namespace mamp::planners
