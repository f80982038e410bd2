#include "solve_timer.h"

#include <chrono>

namespace mamp::bench {

namespace ob = ompl::base;

SolveTimer::SolveTimer(ob::PlannerPtr inner)
    : ob::Planner(inner->getSpaceInformation(), inner->getName()), inner_(std::move(inner)) {
  params_.include(inner_->params());  // shared, not copied: setting one here sets it there
  copyInnerProperties();
}

void SolveTimer::copyInnerProperties() {
  specs_ = inner_->getSpecs();
  plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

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

void SolveTimer::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  inner_->setProblemDefinition(pdef);
}

void SolveTimer::clear() {
  ob::Planner::clear();
  inner_->clear();
}

void SolveTimer::clearQuery() {
  ob::Planner::clearQuery();
  inner_->clearQuery();
}

void SolveTimer::getPlannerData(ob::PlannerData& data) const {
  inner_->getPlannerData(data);
}

void SolveTimer::checkValidity() {
  inner_->checkValidity();
}

void SolveTimer::setup() {
  ob::Planner::setup();
  inner_->setup();
  copyInnerProperties();  // a planner may declare some only once it knows its space
}

}  // namespace mamp::bench
