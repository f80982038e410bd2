// A deliberately broken test plugin: planners that lie about their paths or throw. mamp must
// reject each with a message naming the planner and this plugin, and never crash.
#include <memory>
#include <stdexcept>

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include <mamp/plugin.h>

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

enum class Lie { WallWalker, WrongGoal, NoPath, ThrowsRuntime, ThrowsLogic, ThrowsInt };

class BrokenPlanner : public ob::Planner {
 public:
  BrokenPlanner(const ob::SpaceInformationPtr& si, Lie lie)
      : ob::Planner(si, "Broken"), lie_(lie) {}

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
    const ob::State* start = pdef_->getStartState(0);
    const ob::State* goal = pdef_->getGoal()->as<ob::GoalState>()->getState();
    switch (lie_) {
      case Lie::WallWalker:  // straight from start to goal, whatever is in between
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(si_, start, goal));
        break;
      case Lie::WrongGoal:  // "arrives" without moving
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(si_, start));
        break;
      case Lie::NoPath:
        break;
      case Lie::ThrowsRuntime:
        throw std::runtime_error("deliberate failure in solve");
      case Lie::ThrowsLogic:
        throw std::logic_error("deliberate logic error in solve");
      case Lie::ThrowsInt:
        throw 42;
    }
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  Lie lie_;
};

mamp::planners::PlannerEntry broken(const char* name, Lie lie) {
  return {name, "a deliberately broken test planner", false,
          [lie](const ob::SpaceInformationPtr& si) {
            return std::make_shared<BrokenPlanner>(si, lie);
          }};
}

}  // namespace

MAMP_PLUGIN(registry) {
  registry.addPlanner(broken("wall_walker", Lie::WallWalker));
  registry.addPlanner(broken("wrong_goal", Lie::WrongGoal));
  registry.addPlanner(broken("no_path", Lie::NoPath));
  registry.addPlanner(broken("throws_in_solve", Lie::ThrowsRuntime));
  registry.addPlanner(broken("throws_logic_error", Lie::ThrowsLogic));
  registry.addPlanner(broken("throws_int", Lie::ThrowsInt));
  registry.addPlanner({"throws_in_factory", "a test planner whose factory throws", false,
                       [](const ob::SpaceInformationPtr&) -> ob::PlannerPtr {
                         throw std::runtime_error("deliberate failure in the factory");
                       }});
  registry.addPlanner({"null_factory", "a test planner whose factory makes nothing", false,
                       [](const ob::SpaceInformationPtr&) { return ob::PlannerPtr(); }});
}
