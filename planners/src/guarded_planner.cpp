#include "guarded_planner.h"

#include <ompl/util/Exception.h>

#include "mamp/core/input_error.h"

namespace mamp::planners {

namespace ob = ompl::base;

GuardedPlanner::GuardedPlanner(ob::PlannerPtr inner, std::string registryName, Origin origin)
    : ForwardingPlanner(std::move(inner)),
      registryName_(std::move(registryName)),
      origin_(std::move(origin)) {}

void GuardedPlanner::forward(const char* what, const std::function<void()>& call) const {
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
