#include "mamp/planners/forwarding_planner.h"

namespace mamp::planners {

namespace ob = ompl::base;

ForwardingPlanner::ForwardingPlanner(ob::PlannerPtr inner)
    : ob::Planner(inner->getSpaceInformation(), inner->getName()), inner_(std::move(inner)) {
  params_.include(inner_->params());  // shared: setting one here sets it there
  copyInnerProperties();
}

void ForwardingPlanner::forward(const char*, const std::function<void()>& call) const {
  call();
}

void ForwardingPlanner::copyInnerProperties() {
  specs_ = inner_->getSpecs();
  plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

ob::PlannerStatus ForwardingPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  ob::PlannerStatus status;
  forward("solve()", [&] { status = inner_->solve(ptc); });
  return status;
}

void ForwardingPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  forward("setProblemDefinition()", [&] { inner_->setProblemDefinition(pdef); });
}

void ForwardingPlanner::clear() {
  ob::Planner::clear();
  forward("clear()", [&] { inner_->clear(); });
}

void ForwardingPlanner::clearQuery() {
  ob::Planner::clearQuery();
  forward("clearQuery()", [&] { inner_->clearQuery(); });
}

void ForwardingPlanner::getPlannerData(ob::PlannerData& data) const {
  forward("getPlannerData()", [&] { inner_->getPlannerData(data); });
}

void ForwardingPlanner::checkValidity() {
  forward("checkValidity()", [&] { inner_->checkValidity(); });
}

void ForwardingPlanner::setup() {
  ob::Planner::setup();
  forward("setup()", [&] { inner_->setup(); });
  copyInnerProperties();
}

}  // namespace mamp::planners
