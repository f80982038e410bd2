// ForwardingPlanner: a planner that stands in for another, as the rest of mamp or OMPL's
// benchmark sees it. Every call goes on to the planner inside, through forward(), which a
// subclass overrides to wrap each call (GuardedPlanner names a plugin's exceptions; the benchmark's
// SolveTimer times solve()). The inner planner's parameters are shared, not copied, and its
// specs and progress properties are this one's.
#pragma once

#include <functional>

#include <ompl/base/Planner.h>

namespace mamp::planners {

class ForwardingPlanner : public ompl::base::Planner {
 public:
  explicit ForwardingPlanner(ompl::base::PlannerPtr inner);

  using ompl::base::Planner::solve;  // the overloads taking a time, which call this one
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  void clear() override;
  void clearQuery() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setup() override;
  void checkValidity() override;

  const ompl::base::PlannerPtr& inner() const { return inner_; }

 protected:
  /// Runs `call`, one call on the inner planner named `what` (e.g. "solve()").
  virtual void forward(const char* what, const std::function<void()>& call) const;
  /// The inner planner's specs and progress properties, which it may declare only in setup().
  void copyInnerProperties();

  ompl::base::PlannerPtr inner_;
};

}  // namespace mamp::planners
