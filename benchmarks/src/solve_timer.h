// SolveTimer: a planner as ompl::tools::Benchmark sees it, forwarding everything to the planner
// inside and timing that planner's solve() itself.
//
// Why: OMPL's Benchmark calls solve(ptc, 0.1), which starts a thread to evaluate the condition
// and joins it on return, inside the window it times. That thread sleeps in steps of about a
// millisecond, so OMPL's "time REAL" of a sub-millisecond run reads 0.3-1.3 ms whatever the
// planner did. The time measured here starts when the planner is handed the condition and stops
// when it returns: the same window for every planner, and everything a planner computes (PF's
// C-space and potential included) is inside it.
#pragma once

#include "mamp/planners/forwarding_planner.h"

namespace mamp::bench {

class SolveTimer : public planners::ForwardingPlanner {
 public:
  explicit SolveTimer(ompl::base::PlannerPtr inner) : ForwardingPlanner(std::move(inner)) {}

  using ForwardingPlanner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

  /// Wall-clock seconds of the inner planner's last solve().
  double lastSolveSeconds() const { return lastSolveSeconds_; }

 private:
  double lastSolveSeconds_ = 0.0;
};

}  // namespace mamp::bench
