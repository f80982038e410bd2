#include "mamp/bench/bench_query.h"

#include <algorithm>
#include <filesystem>
#include <random>

#include "mamp/bench/random_world.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/grasping.h"
#include "mamp/core/input_error.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_loader.h"

namespace mamp::bench {

namespace ob = ompl::base;

namespace {

std::string experimentName(std::string label) {
  for (char& c : label)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  return label;
}

[[noreturn]] void fail(const Suite& suite, const std::string& problem) {
  throw InputError(suite.file, 0, 0, problem);
}

int objectNamed(const Suite& suite, const Scene& scene, const std::string& name) {
  const int index = scene.objectIndex(name);
  if (index < 0) fail(suite, "scene " + scene.sourceFile + " has no object named '" + name + "'");
  return index;
}

BenchQuery finish(BenchQuery q) {
  // The validity checker keeps the scene's clearance (half a collision step for an object).
  const std::string why =
      " (it collides, reaches outside the workspace, or comes closer than the clearance)";
  if (!q.si->isValid(q.start->get()))
    throw InputError(q.label, 0, 0, "the query's start is invalid" + why);
  if (!q.si->isValid(q.goal->get()))
    throw InputError(q.label, 0, 0, "the query's goal is invalid" + why);
  q.experiment = experimentName(q.label);
  return q;
}

std::string objectLabel(const Scene& scene, int object, const std::vector<std::string>& atGoal,
                        bool graspable) {
  std::string label = scene.name + " " + scene.objects[object].name;
  if (!atGoal.empty()) {
    label += " |";
    for (const auto& n : atGoal) label += " " + n;
    label += " at goal";
  }
  return graspable ? label + " (graspable)" : label;
}

}  // namespace

BenchQuery objectQuery(const Scene& scene, const std::string& label) {
  BenchQuery q;
  q.label = label;
  q.geometry = std::make_shared<const SceneGeometry>(scene);
  std::vector<ObjectPlacement> world;
  for (int i = 1; i < static_cast<int>(scene.objects.size()); ++i)
    world.push_back({i, scene.objects[i].initial});
  q.si = makeObjectSpaceInformation(q.geometry, 0, world, {});
  q.start = std::make_shared<ob::ScopedState<>>(q.si);
  q.goal = std::make_shared<ob::ScopedState<>>(q.si);
  setPose(q.start->get(), scene.objects[0].initial);
  setPose(q.goal->get(), *scene.objects[0].goal);
  return finish(std::move(q));
}

BenchQuery buildQuery(const Suite& suite, const QuerySpec& spec) {
  const Scene scene = loadScene(resolvePath(suite, spec.scene));
  BenchQuery q;
  q.geometry = std::make_shared<const SceneGeometry>(scene);
  if (spec.kind == QuerySpec::Kind::Object) {
    const int object = objectNamed(suite, scene, spec.object);
    if (!scene.objects[object].goal)
      fail(suite, "object '" + spec.object + "' has no goal in " + spec.scene);
    std::vector<ObjectPlacement> world;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      if (i == object) continue;
      const bool placed = std::find(spec.atGoal.begin(), spec.atGoal.end(),
                                    scene.objects[i].name) != spec.atGoal.end();
      world.push_back({i, placed ? *scene.objects[i].goal : scene.objects[i].initial});
    }
    for (const auto& name : spec.atGoal) objectNamed(suite, scene, name);
    std::vector<PosePredicate> predicates;
    if (spec.graspable) {
      // The arm-planning stage's validity: graspable with the other arms at rest, one collision
      // step inside the arms' reach (sequencing/transfer_planner.cpp).
      const auto geometry = q.geometry;
      const auto rest = geometry->restConfigs();
      const double margin = defaultCollisionStep(scene.workspace);
      predicates.push_back([geometry, object, rest, margin](const Pose2& pose) {
        return isGraspable(*geometry, object, pose, rest, margin);
      });
    }
    q.si = makeObjectSpaceInformation(q.geometry, object, world, {}, std::move(predicates));
    q.start = std::make_shared<ob::ScopedState<>>(q.si);
    q.goal = std::make_shared<ob::ScopedState<>>(q.si);
    setPose(q.start->get(), scene.objects[object].initial);
    setPose(q.goal->get(), *scene.objects[object].goal);
    q.label =
        spec.label.empty() ? objectLabel(scene, object, spec.atGoal, spec.graspable) : spec.label;
    return finish(std::move(q));
  }

  const int arm = scene.armIndex(spec.arm);
  if (arm < 0) fail(suite, "scene " + spec.scene + " has no arm named '" + spec.arm + "'");
  const auto rest = q.geometry->restConfigs();
  q.si = makeArmSpaceInformation(q.geometry, arm, rest, {});
  q.start = std::make_shared<ob::ScopedState<>>(q.si);
  q.goal = std::make_shared<ob::ScopedState<>>(q.si);
  ArmConfig start = rest[arm];
  if (spec.armStart) start = {(*spec.armStart)[0], (*spec.armStart)[1], (*spec.armStart)[2]};
  setArmConfig(q.start->get(), start);
  std::string goalText;
  if (spec.armGoal) {
    setArmConfig(q.goal->get(), {(*spec.armGoal)[0], (*spec.armGoal)[1], (*spec.armGoal)[2]});
    goalText = "a given configuration";
  } else {
    // The first of the arm's holds on the object that is free with the other arms at rest.
    const int object = objectNamed(suite, scene, spec.graspObject);
    const MovableObject& obj = scene.objects[object];
    const Pose2 pose = spec.graspAtGoal ? *obj.goal : obj.initial;
    bool found = false;
    for (const Grasp& grasp : candidateGrasps(scene, object)) {
      for (const ArmHold& hold : grasp.holds) {
        if (hold.arm != arm || found) continue;
        const auto q3 = holdConfiguration(scene, object, pose, hold);
        if (!q3) continue;
        setArmConfig(q.goal->get(), *q3);
        found = q.si->isValid(q.goal->get());
      }
      if (found) break;
    }
    if (!found)
      fail(suite, "arm '" + spec.arm + "' cannot grasp '" + spec.graspObject + "' at its " +
                      (spec.graspAtGoal ? "goal" : "initial pose") +
                      " with the other arms at rest");
    goalText = "grasp " + spec.graspObject + (spec.graspAtGoal ? " at goal" : " at initial");
  }
  q.label = spec.label.empty() ? scene.name + " " + spec.arm + " " +
                                     (spec.armStart ? "given" : "rest") + " to " + goalText
                               : spec.label;
  return finish(std::move(q));
}

std::vector<BenchQuery> randomArmQueries(const Suite& suite, const RandomArmQueries& spec) {
  const Scene scene = loadScene(resolvePath(suite, spec.scene));
  const int arm = scene.armIndex(spec.arm);
  if (arm < 0) fail(suite, "scene " + spec.scene + " has no arm named '" + spec.arm + "'");
  auto geometry = std::make_shared<const SceneGeometry>(scene);
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const auto randomConfig = [&] { return ArmConfig{angle(rng), angle(rng), angle(rng)}; };
  std::vector<BenchQuery> queries;
  for (int attempt = 0; static_cast<int>(queries.size()) < spec.count && attempt < 100000;
       ++attempt) {
    // The other arms somewhere free of each other, the moving arm's start and goal free of them,
    // and the straight motion between those blocked.
    std::vector<ArmConfig> arms = geometry->restConfigs();
    bool free = true;
    for (int other = 0; other < static_cast<int>(arms.size()) && free; ++other) {
      if (other == arm) continue;
      arms[other] = randomConfig();
      free = geometry->firstArmHit(other, arms[other], arms) < 0;
    }
    if (!free) continue;
    BenchQuery q;
    q.geometry = geometry;
    q.si = makeArmSpaceInformation(geometry, arm, arms, {});
    q.start = std::make_shared<ob::ScopedState<>>(q.si);
    q.goal = std::make_shared<ob::ScopedState<>>(q.si);
    setArmConfig(q.start->get(), randomConfig());
    setArmConfig(q.goal->get(), randomConfig());
    if (!q.si->isValid(q.start->get()) || !q.si->isValid(q.goal->get()) ||
        q.si->checkMotion(q.start->get(), q.goal->get()))
      continue;
    q.label = scene.name + " " + spec.arm + " random transit " +
              std::to_string(queries.size() + 1) + " (seed " + std::to_string(spec.seed) + ")";
    queries.push_back(finish(std::move(q)));
  }
  if (static_cast<int>(queries.size()) < spec.count)
    fail(suite, "could not draw " + std::to_string(spec.count) + " blocked transit queries for " +
                    spec.arm);
  return queries;
}

std::vector<BenchQuery> buildQueries(const Suite& suite, const std::string& omplappDir) {
  std::vector<BenchQuery> queries;
  for (const auto& spec : suite.queries) queries.push_back(buildQuery(suite, spec));
  for (int i = 0; i < suite.randomWorlds.count; ++i) {
    const unsigned seed = suite.randomWorlds.seed + static_cast<unsigned>(i);
    queries.push_back(objectQuery(randomWorld(seed, suite.randomWorlds.obstacles),
                                  "random world " + std::to_string(seed) + " ROD"));
  }
  for (const auto& spec : suite.randomArmQueries)
    for (auto& q : randomArmQueries(suite, spec)) queries.push_back(std::move(q));
  (void)omplappDir;  // OMPL.app problems are added by the caller that links the importer
  return queries;
}

}  // namespace mamp::bench
