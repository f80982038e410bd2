// PotentialField micro-benchmarks on koga1992: full solves (a fresh planner, setup, potential and
// best-first search; direct_connection off so the search always runs), reported per expanded
// cell (items = planner->expandedCells()). Validity checks, motion checks and the time spent
// preparing the potential are reported per solve.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include "koga_scene.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/object_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/planners/potential_field.h"

namespace {

namespace ob = ompl::base;
using namespace mamp;
using namespace mamp::planners;

using micro::koga;

struct Query {
  ob::SpaceInformationPtr si;
  std::shared_ptr<ob::ScopedState<>> start, goal;
};

/// `objectName` from its initial pose to its goal, the other objects at their initial poses (or
/// at their goals when `othersAtGoal`).
Query objectQuery(const std::string& objectName, bool othersAtGoal) {
  const Scene& scene = koga()->scene();
  const int object = scene.objectIndex(objectName);
  std::vector<ObjectPlacement> world;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
    if (i != object)
      world.push_back({i, othersAtGoal ? *scene.objects[i].goal : scene.objects[i].initial});
  Query q;
  q.si = makeObjectSpaceInformation(koga(), object, world, {});
  q.start = std::make_shared<ob::ScopedState<>>(q.si);
  q.goal = std::make_shared<ob::ScopedState<>>(q.si);
  setPose(q.start->get(), scene.objects[object].initial);
  setPose(q.goal->get(), *scene.objects[object].goal);
  return q;
}

/// ARM_1 from rest to the transit goal of tests/planners/potential_field_test.cpp, ARM_2 at rest.
Query armTransitQuery() {
  Query q;
  q.si = makeArmSpaceInformation(koga(), 0, koga()->restConfigs(), {});
  q.start = std::make_shared<ob::ScopedState<>>(q.si);
  q.goal = std::make_shared<ob::ScopedState<>>(q.si);
  setArmConfig(q.start->get(), koga()->scene().arms[0].rest);
  setArmConfig(q.goal->get(), {0.9, 0.4, 0.0});
  return q;
}

struct Resolution {
  unsigned positionCells = 0;  // 0: the planner's default
  unsigned thetaCells = 0;
  unsigned jointCells = 0;
};

void runSolves(benchmark::State& state, const Query& q, const Resolution& resolution,
               ob::PlannerStatus::StatusType expected) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::uint64_t expanded = 0, validityChecks = 0, motionChecks = 0;
  double potentialSeconds = 0.0, cells = 0.0;
  for (auto _ : state) {
    auto planner = std::make_shared<PotentialField>(q.si);
    if (resolution.positionCells) planner->setPositionCells(resolution.positionCells);
    if (resolution.thetaCells) planner->setThetaCells(resolution.thetaCells);
    if (resolution.jointCells) planner->setJointCells(resolution.jointCells);
    planner->setDirectConnection(false);
    auto pdef = std::make_shared<ob::ProblemDefinition>(q.si);
    pdef->setStartAndGoalStates(q.start->get(), q.goal->get());
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(600.0));
    if (status != expected) {
      state.SkipWithError(("unexpected planner status: " + status.asString()).c_str());
      break;
    }
    expanded += planner->expandedCells();
    validityChecks += planner->validityChecks();
    motionChecks += planner->motionChecks();
    potentialSeconds += planner->potentialSeconds();
    cells = static_cast<double>(planner->grid()->cellCount());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(expanded));
  using benchmark::Counter;
  state.counters["grid_cells"] = cells;
  state.counters["expanded"] = Counter(static_cast<double>(expanded), Counter::kAvgIterations);
  state.counters["validity_checks"] =
      Counter(static_cast<double>(validityChecks), Counter::kAvgIterations);
  state.counters["motion_checks"] =
      Counter(static_cast<double>(motionChecks), Counter::kAvgIterations);
  state.counters["potential_ms"] = Counter(1e3 * potentialSeconds, Counter::kAvgIterations);
}

// OBJ_2 from its feeder to the corridor's mouth, OBJ_1 and OBJ_3 at their feeders: solvable.
void BM_PotentialFieldObj2Solvable(benchmark::State& state, Resolution resolution) {
  runSolves(state, objectQuery("OBJ_2", false), resolution, ob::PlannerStatus::EXACT_SOLUTION);
}
BENCHMARK_CAPTURE(BM_PotentialFieldObj2Solvable, default_grid, Resolution{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PotentialFieldObj2Solvable, pos64_theta32, Resolution{64, 32, 0})
    ->Unit(benchmark::kMillisecond);

// OBJ_1 with OBJ_2 and OBJ_3 at their goals: OBJ_2 blocks the corridor, so the search expands
// every reachable cell and proves the query infeasible at this resolution.
void BM_PotentialFieldObj1Infeasible(benchmark::State& state, Resolution resolution) {
  runSolves(state, objectQuery("OBJ_1", true), resolution, kInfeasibleStatus);
}
BENCHMARK_CAPTURE(BM_PotentialFieldObj1Infeasible, default_grid, Resolution{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PotentialFieldObj1Infeasible, pos64_theta32, Resolution{64, 32, 0})
    ->Unit(benchmark::kMillisecond);

// ARM_1 transit (joint-grid NF1 potential; the grid wavefront dominates, see potential_ms).
void BM_PotentialFieldArmTransit(benchmark::State& state, Resolution resolution) {
  runSolves(state, armTransitQuery(), resolution, ob::PlannerStatus::EXACT_SOLUTION);
}
BENCHMARK_CAPTURE(BM_PotentialFieldArmTransit, default_grid, Resolution{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PotentialFieldArmTransit, joint32, Resolution{0, 0, 32})
    ->Unit(benchmark::kMillisecond);

}  // namespace
