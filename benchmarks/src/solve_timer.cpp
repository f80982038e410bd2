#include "solve_timer.h"

#include <chrono>

namespace mamp::bench {

namespace ob = ompl::base;

ob::PlannerStatus SolveTimer::solve(const ob::PlannerTerminationCondition& ptc) {
  const auto start = std::chrono::steady_clock::now();
  const auto stop = [&] {
    lastSolveSeconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  try {
    const ob::PlannerStatus status = inner_->solve(ptc);
    stop();
    return status;
  } catch (...) {
    stop();  // OMPL records a run that threw a runtime_error: with the time it took, not 0
    throw;
  }
}

}  // namespace mamp::bench
