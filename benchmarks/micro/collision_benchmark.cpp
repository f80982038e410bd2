// Collision micro-benchmarks on koga1992: one FCL query per body pair (polygon pairs near contact,
// far apart, capsule pairs), then the full placement test the planners ask per state, directly and
// through the OMPL SpaceInformation. Every iteration is one query; inputs come from fixed seeds and
// are cycled from a pool so the branch mix stays the same across runs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "koga_scene.h"
#include "mamp/core/arm_kinematics.h"
#include "mamp/core/collision.h"
#include "mamp/core/object_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_geometry.h"

namespace {

namespace ob = ompl::base;
using namespace mamp;

using micro::kPoolMask;
using micro::kPoolSize;

using micro::koga;

int objectIndex(const std::string& name) {
  return micro::kogaObject(name);
}

int obstacleIndex(const std::string& name) {
  const auto& obstacles = koga()->scene().obstacles;
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("koga1992 has no obstacle " + name);
}

/// Every other object at its initial pose: the world of a first object query.
std::vector<ObjectPlacement> othersAtInitial(int object) {
  std::vector<ObjectPlacement> world;
  const auto& objects = koga()->scene().objects;
  for (int i = 0; i < static_cast<int>(objects.size()); ++i)
    if (i != object) world.push_back({i, objects[i].initial});
  return world;
}

double uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

Vec2 unitVector(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

/// Poses of `body` within `band` of touching the obstacle (signed, along a random ray from a point
/// inside the obstacle), at random orientations: about half of them collide. The contact distance
/// along each ray is found by bisection on shapesCollide itself.
std::vector<Pose2> nearContactPoses(const CollisionShape& body, const CollisionShape& obstacle,
                                    double band, unsigned seed) {
  std::mt19937 rng(seed);
  const Vec2 inside = centroid(obstacle.convexPieces().front());
  const double far = boundingRadius(obstacle.polygon(), inside) + body.boundingRadius() + 0.1;
  std::vector<Pose2> poses;
  while (poses.size() < kPoolSize) {
    const double theta = uniform(rng, -kPi, kPi);
    const Vec2 ray = unitVector(uniform(rng, -kPi, kPi));
    const auto at = [&](double t) {
      const Vec2 p = inside + t * ray;
      return Pose2{p.x(), p.y(), theta};
    };
    if (!shapesCollide(body, at(0.0), obstacle, Pose2{})) continue;  // body origin outside itself
    double lo = 0.0, hi = far;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (shapesCollide(body, at(mid), obstacle, Pose2{}) ? lo : hi) = mid;
    }
    poses.push_back(at(hi + uniform(rng, -band, band)));
  }
  return poses;
}

template <typename Query>
double hitFraction(const std::vector<Pose2>& poses, Query query) {
  std::size_t hits = 0;
  for (const auto& pose : poses) hits += query(pose) ? 1 : 0;
  return static_cast<double>(hits) / static_cast<double>(poses.size());
}

// (a), (b): the moving object's clearance shape against a fixed obstacle, as firstObstacleHit
// asks it, at poses within 0.05 of contact.
void BM_ShapesCollideNearContact(benchmark::State& state, const char* objectName,
                                 const char* obstacleName) {
  const SceneGeometry& geometry = *koga();
  const CollisionShape& body = geometry.clearanceShape(objectIndex(objectName));
  const CollisionShape& obstacle = geometry.obstacleShape(obstacleIndex(obstacleName));
  const auto poses = nearContactPoses(body, obstacle, 0.05, 1992);
  std::size_t i = 0;
  for (auto _ : state) {
    bool hit = shapesCollide(body, poses[i++ & kPoolMask], obstacle, Pose2{});
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_fraction"] = hitFraction(
      poses, [&](const Pose2& pose) { return shapesCollide(body, pose, obstacle, Pose2{}); });
  state.counters["vertices"] =
      static_cast<double>(body.polygon().size() + obstacle.polygon().size());
}
BENCHMARK_CAPTURE(BM_ShapesCollideNearContact, OBJ_2_vs_corridor_floor, "OBJ_2", "corridor_floor");
BENCHMARK_CAPTURE(BM_ShapesCollideNearContact, OBJ_2_vs_block_a, "OBJ_2", "block_a");
BENCHMARK_CAPTURE(BM_ShapesCollideNearContact, OBJ_3_vs_block_a, "OBJ_3", "block_a");
// block_a is a convex pentagon; block_b (an L) is koga1992's non-convex obstacle.
BENCHMARK_CAPTURE(BM_ShapesCollideNearContact, OBJ_3_vs_block_b, "OBJ_3", "block_b");

// (c): two objects farther apart than their bounding disks, as objectsCollide asks it: the
// bounding-disk test answers and FCL is never called.
void BM_ShapesCollideFarApart(benchmark::State& state, const char* movingName,
                              const char* placedName) {
  const SceneGeometry& geometry = *koga();
  const CollisionShape& moving = geometry.clearanceShape(objectIndex(movingName));
  const CollisionShape& placed = geometry.objectShape(objectIndex(placedName));
  const double reach = moving.boundingRadius() + placed.boundingRadius();
  const Aabb2& workspace = geometry.scene().workspace;
  std::mt19937 rng(7);
  std::vector<Pose2> movingPoses, placedPoses;
  for (std::size_t k = 0; k < kPoolSize; ++k) {
    const Pose2 a{uniform(rng, workspace.min.x(), workspace.max.x()),
                  uniform(rng, workspace.min.y(), workspace.max.y()), uniform(rng, -kPi, kPi)};
    const Vec2 b =
        a.position() + uniform(rng, 1.05, 3.0) * reach * unitVector(uniform(rng, -kPi, kPi));
    movingPoses.push_back(a);
    placedPoses.push_back({b.x(), b.y(), uniform(rng, -kPi, kPi)});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kPoolMask;
    bool hit = shapesCollide(moving, movingPoses[k], placed, placedPoses[k]);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_ShapesCollideFarApart, OBJ_2_vs_OBJ_3, "OBJ_2", "OBJ_3");

enum class CapsuleGap { NearContact, Apart, DisjointBoxes };

// (d): an ARM_1 link (radius grown by 2c, as armsCollide does) against an ARM_2 link placed at a
// known segment distance: within 0.05 of touching, 0.3 to 3 apart (FCL's distance runs whenever
// the boxes overlap) or with disjoint bounding boxes (the box test answers).
void BM_CapsulesCollide(benchmark::State& state, CapsuleGap gap) {
  const SceneGeometry& geometry = *koga();
  const Arm& arm1 = geometry.scene().arms[0];
  const Arm& arm2 = geometry.scene().arms[1];
  std::mt19937 rng(11);
  std::vector<Capsule> as, bs;
  std::size_t boxOverlaps = 0;
  while (as.size() < kPoolSize) {
    const ArmConfig q{uniform(rng, -kPi, kPi), uniform(rng, -kPi, kPi), 0.0};
    Capsule a = linkCapsules(arm1, q)[as.size() % 2];
    a.radius += 2.0 * geometry.clearance();
    const double radius = 0.5 * arm2.linkWidth;
    const Vec2 axis = (a.b - a.a).normalized();
    const Vec2 normal = (as.size() % 4 < 2 ? 1.0 : -1.0) * Vec2(-axis.y(), axis.x());
    const double offset =
        gap == CapsuleGap::NearContact ? uniform(rng, -0.05, 0.05) : uniform(rng, 0.3, 3.0);
    // b starts at distance h from an interior point of a's segment and leaves along a direction
    // with a positive normal component, so the segment distance is exactly h.
    const Vec2 foot = a.a + uniform(rng, 0.1, 0.9) * (a.b - a.a);
    const Vec2 start = foot + (a.radius + radius + offset) * normal;
    const Vec2 direction = rotate(normal, uniform(rng, -1.4, 1.4));
    Capsule b{start, start + arm2.link2 * direction, radius};
    if (gap == CapsuleGap::DisjointBoxes) {
      const Vec2 shift(a.bounds().width() + 2.0 * (a.radius + radius) + uniform(rng, 0.1, 3.0),
                       0.0);
      b = Capsule{a.a + shift, a.b + shift, radius};
    }
    boxOverlaps += a.bounds().overlaps(b.bounds()) ? 1 : 0;
    as.push_back(a);
    bs.push_back(b);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kPoolMask;
    bool hit = capsulesCollide(as[k], bs[k]);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
  std::size_t hits = 0;
  for (std::size_t k = 0; k < kPoolSize; ++k) hits += capsulesCollide(as[k], bs[k]) ? 1 : 0;
  state.counters["hit_fraction"] = static_cast<double>(hits) / kPoolSize;
  state.counters["box_overlap_fraction"] = static_cast<double>(boxOverlaps) / kPoolSize;
}
BENCHMARK_CAPTURE(BM_CapsulesCollide, near_contact, CapsuleGap::NearContact);
BENCHMARK_CAPTURE(BM_CapsulesCollide, apart, CapsuleGap::Apart);
BENCHMARK_CAPTURE(BM_CapsulesCollide, disjoint_boxes, CapsuleGap::DisjointBoxes);

/// Uniform poses over the workspace for `object` (the others at their initial poses), keeping
/// only the free ones when `validOnly`.
std::vector<Pose2> placementPoses(int object, bool validOnly, unsigned seed) {
  const SceneGeometry& geometry = *koga();
  const auto world = othersAtInitial(object);
  const Aabb2& workspace = geometry.scene().workspace;
  std::mt19937 rng(seed);
  std::vector<Pose2> poses;
  while (poses.size() < kPoolSize) {
    const Pose2 pose{uniform(rng, workspace.min.x(), workspace.max.x()),
                     uniform(rng, workspace.min.y(), workspace.max.y()), uniform(rng, -kPi, kPi)};
    if (!validOnly || geometry.objectPlacementFree(object, pose, world)) poses.push_back(pose);
  }
  return poses;
}

// (e): the full validity test of an object pose (workspace, every obstacle, every placed object),
// at free poses (every test runs to the end) or uniform ones (the planner's mix of early exits).
void BM_ObjectPlacementFree(benchmark::State& state, const char* objectName, bool validOnly) {
  const SceneGeometry& geometry = *koga();
  const int object = objectIndex(objectName);
  const auto world = othersAtInitial(object);
  const auto poses = placementPoses(object, validOnly, 1992u + static_cast<unsigned>(object));
  std::size_t i = 0;
  for (auto _ : state) {
    bool free = geometry.objectPlacementFree(object, poses[i++ & kPoolMask], world);
    benchmark::DoNotOptimize(free);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_fraction"] = hitFraction(
      poses, [&](const Pose2& pose) { return geometry.objectPlacementFree(object, pose, world); });
}
BENCHMARK_CAPTURE(BM_ObjectPlacementFree, OBJ_1_valid, "OBJ_1", true);
BENCHMARK_CAPTURE(BM_ObjectPlacementFree, OBJ_2_valid, "OBJ_2", true);
BENCHMARK_CAPTURE(BM_ObjectPlacementFree, OBJ_3_valid, "OBJ_3", true);
BENCHMARK_CAPTURE(BM_ObjectPlacementFree, OBJ_1_uniform, "OBJ_1", false);
BENCHMARK_CAPTURE(BM_ObjectPlacementFree, OBJ_2_uniform, "OBJ_2", false);
BENCHMARK_CAPTURE(BM_ObjectPlacementFree, OBJ_3_uniform, "OBJ_3", false);

// (f): the same poses through SpaceInformation::isValid, as every OMPL planner asks it (bounds
// check, virtual dispatch, state unpacking and the check counter on top of (e)).
void BM_SpaceInformationIsValid(benchmark::State& state, const char* objectName, bool validOnly) {
  const int object = objectIndex(objectName);
  const auto si = makeObjectSpaceInformation(koga(), object, othersAtInitial(object), {});
  const auto poses = placementPoses(object, validOnly, 1992u + static_cast<unsigned>(object));
  std::vector<ob::State*> states;
  for (const auto& pose : poses) {
    states.push_back(si->allocState());
    setPose(states.back(), pose);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    bool valid = si->isValid(states[i++ & kPoolMask]);
    benchmark::DoNotOptimize(valid);
  }
  state.SetItemsProcessed(state.iterations());
  std::size_t valid = 0;
  for (const auto* s : states) valid += si->isValid(s) ? 1 : 0;
  state.counters["valid_fraction"] = static_cast<double>(valid) / kPoolSize;
  for (auto* s : states) si->freeState(s);
}
BENCHMARK_CAPTURE(BM_SpaceInformationIsValid, OBJ_1_valid, "OBJ_1", true);
BENCHMARK_CAPTURE(BM_SpaceInformationIsValid, OBJ_2_valid, "OBJ_2", true);
BENCHMARK_CAPTURE(BM_SpaceInformationIsValid, OBJ_3_valid, "OBJ_3", true);
BENCHMARK_CAPTURE(BM_SpaceInformationIsValid, OBJ_1_uniform, "OBJ_1", false);
BENCHMARK_CAPTURE(BM_SpaceInformationIsValid, OBJ_2_uniform, "OBJ_2", false);
BENCHMARK_CAPTURE(BM_SpaceInformationIsValid, OBJ_3_uniform, "OBJ_3", false);

}  // namespace
