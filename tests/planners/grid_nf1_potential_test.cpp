#include "mamp/planners/grid_nf1_potential.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <random>

#include <ompl/base/ScopedState.h>

#include "mamp/core/arm_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;

// ARM_1 of koga1992 on its (q1, q2) grid with ARM_2 reaching into its workspace, so that some
// cells are blocked and the wave has to go around them.
struct ArmGridQuery {
  ob::SpaceInformationPtr si;
  std::unique_ptr<StateGrid> grid;
  ob::ScopedState<> goal;

  explicit ArmGridQuery(unsigned jointCells = 32)
      : si([] {
          const Scene scene = loadScene(test::sourcePath("scenes/koga1992.yaml"));
          auto geometry = std::make_shared<SceneGeometry>(scene);
          std::vector<ArmConfig> arms = geometry->restConfigs();
          arms[1] = {-2.55, 0.0, 0.0};  // stretched towards ARM_1's base
          return makeArmSpaceInformation(geometry, 0, arms, {});
        }()),
        goal(si) {
    GridResolution resolution;
    resolution.jointCells = jointCells;
    // As the planner builds it: the wrist, which no check depends on, is left out.
    grid = std::make_unique<StateGrid>(si->getStateSpace(), resolution,
                                       std::vector<bool>{false, false, true});
    setArmConfig(goal.get(), {0.9, 0.4, 0.0});
  }
};

// The breadth-first wave written out on its own: distance from the goal cell through valid cells.
std::vector<double> referenceWave(const ArmGridQuery& q) {
  const StateGrid& grid = *q.grid;
  std::vector<double> distance(grid.cellCount(), std::numeric_limits<double>::infinity());
  ob::ScopedState<> probe(q.si);
  probe = q.goal;
  const auto valid = [&](std::size_t cell) {
    grid.cellCenter(cell, probe.get());
    return q.si->isValid(probe.get());
  };
  const std::size_t goalCell = grid.cellOf(q.goal.get());
  distance[goalCell] = 0.0;
  std::deque<std::size_t> queue{goalCell};
  while (!queue.empty()) {
    const std::size_t cell = queue.front();
    queue.pop_front();
    for (unsigned d = 0; d < grid.directionCount(); ++d) {
      const std::size_t n = grid.neighbour(cell, d);
      if (n == StateGrid::kNoCell || std::isfinite(distance[n]) || !valid(n)) continue;
      distance[n] = distance[cell] + 1.0;
      queue.push_back(n);
    }
  }
  return distance;
}

TEST(GridNf1Potential, LazyValuesAreThoseOfTheWholeWaveInAnyOrderOfAsking) {
  const ArmGridQuery q;
  ASSERT_TRUE(q.si->isValid(q.goal.get()));
  const std::vector<double> expected = referenceWave(q);
  ASSERT_GT(std::count(expected.begin(), expected.end(), std::numeric_limits<double>::infinity()),
            0)
      << "the scene should block some cells";
  std::vector<std::size_t> order(q.grid->cellCount());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto never = ob::plannerNonTerminatingCondition();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    CellValidity validity(*q.grid, *q.si, q.goal.get());
    GridNf1Potential potential;
    ASSERT_TRUE(potential.prepare(*q.grid, q.si, validity, q.goal.get(), never));
    for (std::size_t cell : order)
      ASSERT_EQ(potential.value(cell, nullptr), expected[cell]) << "cell " << cell;
  }
}

TEST(GridNf1Potential, ChecksOnlyTheCellsOnTheWayToTheOneAsked) {
  const ArmGridQuery q;
  const std::vector<double> expected = referenceWave(q);
  const auto never = ob::plannerNonTerminatingCondition();
  // A cell eight steps from the goal along q1, with the way there open: the reverse search goes
  // straight to it. A breadth-first wave would check every cell within eight steps first.
  const std::size_t goalCell = q.grid->cellOf(q.goal.get());
  std::size_t far = goalCell;
  for (int k = 0; k < 8; ++k) far = q.grid->neighbour(far, 1);
  ASSERT_EQ(expected[far], 8.0) << "the way along q1 should be open";
  CellValidity lazy(*q.grid, *q.si, q.goal.get());
  GridNf1Potential potential;
  potential.prepare(*q.grid, q.si, lazy, q.goal.get(), never);
  EXPECT_EQ(potential.value(far, nullptr), 8.0);
  EXPECT_LE(lazy.checks(), 9u * q.grid->directionCount());
  const auto ball = static_cast<std::size_t>(
      std::count_if(expected.begin(), expected.end(), [](double v) { return v <= 8.0; }));
  EXPECT_GT(ball, 2u * lazy.checks());

  CellValidity whole(*q.grid, *q.si, q.goal.get());
  GridNf1Potential complete;
  complete.prepare(*q.grid, q.si, whole, q.goal.get(), never);
  complete.completeWave();
  const auto reachable = static_cast<std::size_t>(
      std::count_if(expected.begin(), expected.end(), [](double v) { return std::isfinite(v); }));
  EXPECT_EQ(complete.reachedCells(), reachable);
  EXPECT_GT(whole.checks(), 5u * lazy.checks());
}

TEST(GridNf1Potential, AFiredConditionStopsTheWave) {
  const ArmGridQuery q(256);  // 65,536 cells: the condition is checked every 4096 of them
  CellValidity validity(*q.grid, *q.si, q.goal.get());
  GridNf1Potential potential;
  const ob::PlannerTerminationCondition fired([] { return true; });
  potential.prepare(*q.grid, q.si, validity, q.goal.get(), fired);
  potential.completeWave();
  // It stops at its first check of the condition, after 4096 cells of frontier.
  EXPECT_LT(potential.reachedCells(), q.grid->cellCount() / 4);
  EXPECT_LE(validity.checks(), 4096u * q.grid->directionCount());
  const std::size_t far = q.grid->cellCount() - 1;  // a corner: not reached by then
  EXPECT_EQ(potential.value(far, nullptr), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace mamp::planners
