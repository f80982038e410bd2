// The informed sampler mamp gives anytime planners samples near the start-goal segment when the
// goal's orientation differs from the start's (OMPL 1.5's BIT* lower bound refused all of it), and
// BIT* and ABIT* then solve the corridor query they timed out on.
#include "mamp/planners/path_length_objective.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "mamp/planners/path_query.h"
#include "support/object_query.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;

/// Samples drawn as BIT* draws its batches in OMPL 1.5 (the lower bound is the start-goal
/// heuristic cost) whose x-y path length through them is shorter than that cost: the states of
/// the ellipse around the start-goal segment.
int samplesInsideTheEllipse(const ob::OptimizationObjectivePtr& objective,
                            const test::ObjectQuery& q) {
  auto problem = std::make_shared<ob::ProblemDefinition>(q.si);
  problem->setStartAndGoalStates(*q.start, *q.goal);
  problem->setOptimizationObjective(objective);
  const ob::Cost least = objective->motionCostHeuristic(q.start->get(), q.goal->get());
  auto sampler = objective->allocInformedStateSampler(problem, 1000);
  const auto xy = [](const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return std::array<double, 2>{se2->getX(), se2->getY()};
  };
  const auto a = xy(q.start->get()), b = xy(q.goal->get());
  ob::ScopedState<> state(q.si);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    if (!sampler->sampleUniform(state.get(), least,
                                ob::Cost(std::numeric_limits<double>::infinity())))
      continue;
    const auto p = xy(state.get());
    const double through =
        std::hypot(p[0] - a[0], p[1] - a[1]) + std::hypot(p[0] - b[0], p[1] - b[1]);
    if (through < least.value()) ++inside;
  }
  return inside;
}

TEST(PathLengthObjective, SamplesAroundTheStartGoalSegmentWhenTheGoalIsTurned) {
  ompl::RNG::setSeed(7);
  // The corridor's goal is turned a quarter turn from its start: the ellipse's half-axes are 5.9
  // and 2.1 (its major axis is the SE(2) distance, 10.94 + 0.5 * pi / 2).
  const auto q = test::makeObjectQuery("tests/data/scenes/corridor.yaml", "block");
  // It covers about half of the 12 x 6 workspace: about 1000 of the 2000 uniform draws.
  EXPECT_GT(samplesInsideTheEllipse(std::make_shared<PathLengthObjective>(q.si), q), 500);
  // The premise of the workaround: OMPL's own sampler, measuring cost on x-y only, refuses every
  // state there for that lower bound. (If OMPL's sampler learns SE(2) costs, this fails: the
  // workaround may then go.)
  EXPECT_EQ(samplesInsideTheEllipse(std::make_shared<ob::PathLengthOptimizationObjective>(q.si), q),
            0);
}

TEST(PathLengthObjective, BitStarAndAbitStarSolveTheCorridor) {
  ompl::RNG::setSeed(3);
  const auto q = test::makeObjectQuery("tests/data/scenes/corridor.yaml", "block");
  for (const char* planner : {"BITstar", "ABITstar"}) {
    // solvePathQuery checks the returned path with the space's motion validator.
    const auto outcome =
        solvePathQuery(q.si, q.start->get(), q.goal->get(), PlannerSpec(planner), {10.0, false});
    EXPECT_TRUE(outcome.solved) << planner << ": " << outcome.status.asString();
  }
}

}  // namespace
}  // namespace mamp::planners
