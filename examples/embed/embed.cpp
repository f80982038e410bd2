// A program that links mamp's libraries, defines a planner of its own, registers it in-process
// (no plugin) and runs the whole pipeline with it: embed SCENE.yaml [PLAN.json]
#include <iostream>
#include <memory>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <mamp/core/scene_loader.h>
#include <mamp/planners/planner_registry.h>
#include <mamp/sequencing/pipeline.h>
#include <mamp/sequencing/plan_io.h>
#include <mamp/sequencing/plan_validator.h>

namespace ob = ompl::base;

// Tries the straight motion first; when it is blocked, asks RRTConnect.
class StraightOrRrt : public ob::Planner {
 public:
  explicit StraightOrRrt(const ob::SpaceInformationPtr& si)
      : ob::Planner(si, "StraightOrRrt"), rrt_(std::make_shared<ompl::geometric::RRTConnect>(si)) {}
  void setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) override {
    ob::Planner::setProblemDefinition(pdef);
    rrt_->setProblemDefinition(pdef);
  }
  void clear() override { ob::Planner::clear(), rrt_->clear(); }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    const ob::State* start = pdef_->getStartState(0);
    const ob::State* goal = pdef_->getGoal()->as<ob::GoalState>()->getState();
    if (!si_->checkMotion(start, goal)) return rrt_->solve(ptc);
    pdef_->addSolutionPath(std::make_shared<ompl::geometric::PathGeometric>(si_, start, goal));
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  ob::PlannerPtr rrt_;
};

int main(int argc, char** argv) {
  if (argc < 2) return std::cerr << "usage: embed SCENE.yaml [PLAN.json]\n", 2;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);  // before any planner exists: same scene, same plan
  mamp::planners::registerPlanner(
      {"straight_or_rrt", "straight motion, else RRTConnect", false,
       [](const ob::SpaceInformationPtr& si) { return std::make_shared<StraightOrRrt>(si); }});
  const mamp::Scene scene = mamp::loadScene(argv[1]);
  mamp::sequencing::PipelineConfig config;
  config.planning.objectPlanner = config.planning.armPlanner =
      mamp::planners::PlannerSpec("straight_or_rrt");
  config.planning.timeLimit = 1.0;
  mamp::sequencing::ManipulationPipeline pipeline(std::make_shared<mamp::SceneGeometry>(scene),
                                                  config);
  const mamp::sequencing::PipelineResult result = pipeline.run();
  if (!result.plan) return std::cerr << "no plan\n", 1;
  const auto report = mamp::sequencing::validatePlan(scene, *result.plan);
  std::cout << "makespan " << result.plan->makespan << " s, " << report.summary() << "\n";
  if (argc > 2 && report.valid()) mamp::sequencing::writePlan(*result.plan, scene, argv[2]);
  return report.valid() ? 0 : 4;
}
