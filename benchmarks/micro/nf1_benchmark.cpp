// NF1 micro-benchmarks on koga1992, per cell: the workspace bitmap (rasterising the obstacles and
// the objects held still, as WorkspaceNf1Potential does), the NF1 wavefront over it, and the
// distances over an arm's joint grid (GridNf1Potential, all of them), which checks every cell
// it reaches for validity.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>

#include "koga_scene.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/object_space.h"
#include "mamp/core/occupancy_bitmap.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/rigid_body_workspace.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/planners/cell_validity.h"
#include "mamp/planners/grid_nf1_potential.h"
#include "mamp/planners/nf1.h"
#include "mamp/planners/state_grid.h"
#include "mamp/planners/workspace_nf1_potential.h"

namespace {

namespace ob = ompl::base;
using namespace mamp;
using namespace mamp::planners;

using micro::koga;

/// OBJ_2's last query: the other objects already at their goals, rasterised with the obstacles.
const RigidBodyWorkspace& obj2Workspace() {
  static const RigidBodyWorkspace workspace = [] {
    const Scene& scene = koga()->scene();
    const int object = scene.objectIndex("OBJ_2");
    RigidBodyWorkspace w;
    w.workspace = scene.workspace;
    for (const auto& obstacle : scene.obstacles) w.staticObstacles.push_back(obstacle.polygon);
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
      if (i != object)
        w.staticObstacles.push_back(transformed(scene.objects[i].polygon, *scene.objects[i].goal));
    w.body = scene.objects[object].polygon;
    return w;
  }();
  return workspace;
}

/// The bitmap WorkspaceNf1Potential builds.
OccupancyBitmap makeBitmap(const RigidBodyWorkspace& workspace, int cells) {
  return workspaceBitmap(workspace, static_cast<unsigned>(cells));
}

double cellCount(const OccupancyBitmap& bitmap) {
  return static_cast<double>(bitmap.width()) * bitmap.height();
}

void BM_BitmapRasterise(benchmark::State& state) {
  const auto& workspace = obj2Workspace();
  const int cells = static_cast<int>(state.range(0));
  double total = 0.0;
  for (auto _ : state) {
    OccupancyBitmap bitmap = makeBitmap(workspace, cells);
    benchmark::DoNotOptimize(bitmap);
    total += cellCount(bitmap);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(total));
  const OccupancyBitmap bitmap = makeBitmap(workspace, cells);
  state.counters["cells"] = cellCount(bitmap);
  state.counters["blocked_fraction"] =
      static_cast<double>(bitmap.blockedCount()) / cellCount(bitmap);
}
BENCHMARK(BM_BitmapRasterise)->ArgName("cells")->Arg(64)->Arg(128)->Arg(256)->Arg(512);

// One wavefront from OBJ_2's first control point at its goal, as WorkspaceNf1Potential::prepare
// computes two per query.
void BM_Nf1Field(benchmark::State& state) {
  const auto& workspace = obj2Workspace();
  const OccupancyBitmap bitmap = makeBitmap(workspace, static_cast<int>(state.range(0)));
  const Pose2 goal = *koga()->scene().objects[koga()->scene().objectIndex("OBJ_2")].goal;
  const Vec2 seed =
      transformPoint(goal, WorkspaceNf1Potential::chooseControlPoints(workspace.body).front());
  for (auto _ : state) {
    Nf1Field field(bitmap, seed);
    benchmark::DoNotOptimize(field);
  }
  const Nf1Field field(bitmap, seed);
  const std::vector<std::uint32_t> values = field.values();
  const auto reached = std::count_if(values.begin(), values.end(),
                                     [](std::uint32_t v) { return v != Nf1Field::kUnreached; });
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cellCount(bitmap)));
  state.counters["cells"] = cellCount(bitmap);
  state.counters["reached_fraction"] = static_cast<double>(reached) / cellCount(bitmap);
}
BENCHMARK(BM_Nf1Field)->ArgName("cells")->Arg(64)->Arg(128)->Arg(256)->Arg(512);

// The whole workspace potential of one object query, as PotentialField builds it per solve: the
// bitmap, the centre field's grown bitmap, and the three wavefronts from OBJ_2's goal.
void BM_WorkspacePotential(benchmark::State& state) {
  const auto& workspace = obj2Workspace();
  const unsigned cells = static_cast<unsigned>(state.range(0));
  const auto si = makeObjectSpaceInformation(koga(), koga()->scene().objectIndex("OBJ_2"), {}, {});
  ob::ScopedState<> goal(si);
  setPose(goal.get(), *koga()->scene().objects[koga()->scene().objectIndex("OBJ_2")].goal);
  const StateGrid grid(si->getStateSpace(), GridResolution{});
  CellValidity validity(grid, *si, goal.get());
  const auto never = ob::plannerNonTerminatingCondition();
  for (auto _ : state) {
    WorkspaceNf1Potential potential(workspace, cells, Arbitration::Sum, 0.1, true);
    bool done = potential.prepare(grid, si, validity, goal.get(), never);
    benchmark::DoNotOptimize(done);
  }
  state.counters["cells"] = static_cast<double>(cells) * cells;
}
BENCHMARK(BM_WorkspacePotential)->ArgName("cells")->Arg(64)->Arg(128)->Arg(256);

// GridNf1Potential's every distance (prepare, then completeWave) on ARM_1's joint grid (ARM_2 at
// rest) towards the transit goal of tests/planners/potential_field_test.cpp: the worst case of
// its lazy search. `cached_validity` 0: a fresh CellValidity each time (one isValid per reached
// cell); 1: every cell's validity already known, which leaves the search alone.
void BM_GridNf1Prepare(benchmark::State& state) {
  const auto& geometry = koga();
  const auto si = makeArmSpaceInformation(geometry, 0, geometry->restConfigs(), {});
  GridResolution resolution;
  resolution.jointCells = static_cast<unsigned>(state.range(0));
  const StateGrid grid(si->getStateSpace(), resolution);
  const bool cached = state.range(1) != 0;
  ob::ScopedState<> goal(si);
  setArmConfig(goal.get(), {0.9, 0.4, 0.0});
  const auto never = ob::plannerNonTerminatingCondition();
  CellValidity warm(grid, *si, goal.get());
  GridNf1Potential potential;
  if (cached) {
    potential.prepare(grid, si, warm, goal.get(), never);
    potential.completeWave();
  }
  std::uint64_t checks = 0;
  for (auto _ : state) {
    if (cached) {
      bool done = potential.prepare(grid, si, warm, goal.get(), never);
      potential.completeWave();
      benchmark::DoNotOptimize(done);
    } else {
      CellValidity validity(grid, *si, goal.get());
      bool done = potential.prepare(grid, si, validity, goal.get(), never);
      potential.completeWave();
      benchmark::DoNotOptimize(done);
      checks += validity.checks();
    }
  }
  const double cells = static_cast<double>(grid.cellCount());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.cellCount()));
  state.counters["cells"] = cells;
  state.counters["reached_fraction"] = static_cast<double>(potential.reachedCells()) / cells;
  if (!cached)
    state.counters["validity_checks"] =
        benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GridNf1Prepare)
    ->ArgNames({"joint_cells", "cached_validity"})
    ->ArgsProduct({{32, 64}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
