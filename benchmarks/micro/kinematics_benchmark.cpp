// Kinematics micro-benchmarks on koga1992's ARM_1 and OBJ_2: forward and inverse kinematics per
// call, and the grasp tests the transfer planner asks per object pose (graspConfiguration for one
// candidate grasp, isGraspable over all of them). Inputs from fixed seeds, cycled from a pool.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "koga_scene.h"
#include "mamp/core/arm_kinematics.h"
#include "mamp/core/grasping.h"
#include "mamp/core/scene_geometry.h"

namespace {

using namespace mamp;

using micro::kPoolMask;
using micro::kPoolSize;

using micro::koga;

double uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Arm& arm = koga()->scene().arms[0];
  std::mt19937 rng(3);
  std::vector<ArmConfig> configs(kPoolSize);
  for (auto& q : configs)
    q = {uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi)};
  std::size_t i = 0;
  for (auto _ : state) {
    ArmPose pose = forwardKinematics(arm, configs[i++ & kPoolMask]);
    benchmark::DoNotOptimize(pose);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematics);

// Wrist targets uniform over ARM_1's reachable annulus, random wrist angles; every call solves.
void BM_InverseKinematics(benchmark::State& state, ElbowBranch branch) {
  const Arm& arm = koga()->scene().arms[0];
  const double inner = std::abs(arm.link1 - arm.link2), outer = arm.link1 + arm.link2;
  std::mt19937 rng(5);
  std::vector<Vec2> points(kPoolSize);
  std::vector<double> angles(kPoolSize);
  for (std::size_t k = 0; k < kPoolSize; ++k) {
    const double r = std::sqrt(uniform(rng, inner * inner, outer * outer));
    const double a = uniform(rng, -kPi, kPi);
    points[k] = arm.base + r * Vec2(std::cos(a), std::sin(a));
    angles[k] = uniform(rng, -kPi, kPi);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kPoolMask;
    auto q = inverseKinematics(arm, points[k], angles[k], branch);
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_InverseKinematics, positive, ElbowBranch::Positive);
BENCHMARK_CAPTURE(BM_InverseKinematics, negative, ElbowBranch::Negative);

/// Free OBJ_2 poses uniform over the workspace (OBJ_1 and OBJ_3 at their feeders): the poses the
/// graspability predicate is asked about, after the collision test.
std::vector<Pose2> freeObj2Poses() {
  const SceneGeometry& geometry = *koga();
  const Scene& scene = geometry.scene();
  const int object = scene.objectIndex("OBJ_2");
  std::vector<ObjectPlacement> world;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
    if (i != object) world.push_back({i, scene.objects[i].initial});
  std::mt19937 rng(1992);
  std::vector<Pose2> poses;
  while (poses.size() < kPoolSize) {
    const Pose2 pose{uniform(rng, scene.workspace.min.x(), scene.workspace.max.x()),
                     uniform(rng, scene.workspace.min.y(), scene.workspace.max.y()),
                     uniform(rng, -kPi, kPi)};
    if (geometry.objectPlacementFree(object, pose, world)) poses.push_back(pose);
  }
  return poses;
}

// One two-arm candidate grasp of OBJ_2 (cycling through all 8) at one pose: IK of both holds,
// then the holding arms against each other (and every other arm at rest).
void BM_GraspConfiguration(benchmark::State& state) {
  const SceneGeometry& geometry = *koga();
  const int object = geometry.scene().objectIndex("OBJ_2");
  const auto grasps = candidateGrasps(geometry.scene(), object);
  const auto rest = geometry.restConfigs();
  const auto poses = freeObj2Poses();
  // Pool entry k: pose k with grasp k mod 8 (random poses, so an even mix of both).
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kPoolMask;
    auto configs = graspConfiguration(geometry, object, poses[k], grasps[k % grasps.size()], rest);
    benchmark::DoNotOptimize(configs);
  }
  state.SetItemsProcessed(state.iterations());
  std::size_t realisable = 0;
  for (std::size_t k = 0; k < kPoolSize; ++k)
    realisable +=
        graspConfiguration(geometry, object, poses[k], grasps[k % grasps.size()], rest) ? 1 : 0;
  state.counters["candidate_grasps"] = static_cast<double>(grasps.size());
  state.counters["realisable_fraction"] = static_cast<double>(realisable) / kPoolSize;
}
BENCHMARK(BM_GraspConfiguration);

// isGraspable for OBJ_2 at one pose: tries the candidate grasps until one is realisable.
void BM_IsGraspable(benchmark::State& state) {
  const SceneGeometry& geometry = *koga();
  const int object = geometry.scene().objectIndex("OBJ_2");
  const auto rest = geometry.restConfigs();
  const auto poses = freeObj2Poses();
  std::size_t i = 0;
  for (auto _ : state) {
    bool graspable = isGraspable(geometry, object, poses[i++ & kPoolMask], rest);
    benchmark::DoNotOptimize(graspable);
  }
  state.SetItemsProcessed(state.iterations());
  std::size_t graspable = 0;
  for (const auto& pose : poses) graspable += isGraspable(geometry, object, pose, rest) ? 1 : 0;
  state.counters["graspable_fraction"] = static_cast<double>(graspable) / kPoolSize;
}
BENCHMARK(BM_IsGraspable);

}  // namespace
