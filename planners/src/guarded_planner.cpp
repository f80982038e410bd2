#include "guarded_planner.h"

#include <ompl/util/Exception.h>

#include "mamp/core/input_error.h"

namespace mamp::planners {

namespace ob = ompl::base;

GuardedPlanner::GuardedPlanner(ob::PlannerPtr inner, std::string registryName, Origin origin)
    : ob::Planner(inner->getSpaceInformation(), inner->getName()),
      inner_(std::move(inner)),
      registryName_(std::move(registryName)),
      origin_(std::move(origin)) {
  // The inner planner's parameters are shared, not copied: setting one here sets it there.
  params_.include(inner_->params());
  copyInnerProperties();
}

void GuardedPlanner::copyInnerProperties() {
  specs_ = inner_->getSpecs();
  plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

template <typename Call>
void GuardedPlanner::guarded(const char* what, Call&& call) const {
  const auto fail = [&](const std::string& why) {
    throw InputError(origin_.place(), 0, 0,
                     "planner '" + registryName_ + "' (" + origin_.describe() + ") threw in " +
                         what + ": " + why);
  };
  try {
    call();
  } catch (const std::exception& e) {
    fail(e.what());
  } catch (...) {
    fail("an exception that is not a std::exception");
  }
}

void GuardedPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  guarded("setProblemDefinition()", [&] { inner_->setProblemDefinition(pdef); });
}

ob::PlannerStatus GuardedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  ob::PlannerStatus status;
  guarded("solve()", [&] { status = inner_->solve(ptc); });
  return status;
}

void GuardedPlanner::clear() {
  ob::Planner::clear();
  guarded("clear()", [&] { inner_->clear(); });
}

void GuardedPlanner::clearQuery() {
  ob::Planner::clearQuery();
  guarded("clearQuery()", [&] { inner_->clearQuery(); });
}

void GuardedPlanner::getPlannerData(ob::PlannerData& data) const {
  guarded("getPlannerData()", [&] { inner_->getPlannerData(data); });
}

void GuardedPlanner::checkValidity() {
  guarded("checkValidity()", [&] { inner_->checkValidity(); });
}

void GuardedPlanner::setup() {
  ob::Planner::setup();
  const std::string prefix =
      "planner '" + registryName_ + "' (" + origin_.describe() + ") setup(): ";
  try {
    inner_->setup();
  } catch (const std::exception& e) {
    throw ompl::Exception(prefix + e.what());
  } catch (...) {
    throw ompl::Exception(prefix + "an exception that is not a std::exception");
  }
  copyInnerProperties();  // a planner may declare some only once it knows its space
}

}  // namespace mamp::planners
