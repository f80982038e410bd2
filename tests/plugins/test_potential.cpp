// A test plugin adding a potential for pf: the distance to the goal, under the name
// "test_distance". Its name() says it came from here, so tests can see that pf used it.
#include <memory>

#include <mamp/plugin.h>

namespace {

class TestDistance : public mamp::planners::GridPotential {
 public:
  std::string name() const override { return "test_distance (plugin)"; }
  bool prepare(const mamp::planners::StateGrid&, const ompl::base::SpaceInformationPtr& si,
               mamp::planners::CellValidity&, const ompl::base::State* goal,
               const ompl::base::PlannerTerminationCondition&) override {
    si_ = si;
    goal_ = goal;
    return true;
  }
  double value(std::size_t, const ompl::base::State* state) const override {
    return si_->distance(state, goal_);
  }

 private:
  ompl::base::SpaceInformationPtr si_;
  const ompl::base::State* goal_ = nullptr;
};

}  // namespace

MAMP_PLUGIN(registry) {
  registry.addPotential(
      "test_distance", "the distance to the goal (test plugin)",
      [](const ompl::base::SpaceInformationPtr&) { return std::make_shared<TestDistance>(); });
}
