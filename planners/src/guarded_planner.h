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

#include <ompl/base/Planner.h>

#include "mamp/planners/planner_registry.h"

namespace mamp::planners {

class GuardedPlanner : public ompl::base::Planner {
 public:
  GuardedPlanner(ompl::base::PlannerPtr inner, std::string registryName, Origin origin);

  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void clearQuery() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setup() override;
  void checkValidity() override;

  const ompl::base::PlannerPtr& inner() const { return inner_; }

 private:
  /// Runs `call` on the inner planner; an exception becomes an InputError naming it.
  template <typename Call>
  void guarded(const char* what, Call&& call) const;
  void copyInnerProperties();

  ompl::base::PlannerPtr inner_;
  std::string registryName_;
  Origin origin_;
};

}  // namespace mamp::planners
