// Builds plans by hand for the plan tests, valid by construction: arms move by joint-space
// interpolation, held objects along straight SE(2) lines with the arms put on their grasp points by
// inverse kinematics, and every step is subdivided until nothing moves more than `stepFraction` of
// max_step between frames. The tests then break copies of these plans one rule at a time.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/scene.h"
#include "mamp/core/scene_loader.h"
#include "mamp/sequencing/plan.h"
#include "support/test_paths.h"

namespace mamp::test {

using sequencing::EventType;
using sequencing::HeldGrasp;
using sequencing::Plan;
using sequencing::PlanEvent;
using sequencing::PlanFrame;

inline Scene loadTestScene(const std::string& name) {
  return loadScene(sourcePath("tests/data/scenes/" + name));
}

class PlanBuilder {
 public:
  PlanBuilder(const Scene& scene, double maxStep, double stepFraction = 0.8, double dt = 0.05)
      : scene_(scene), step_(stepFraction * maxStep), dt_(dt) {
    PlanFrame first;
    first.t = 0.0;
    for (const auto& arm : scene.arms) first.arms.push_back(arm.rest);
    for (const auto& object : scene.objects) first.objects.push_back(object.initial);
    first.holding.assign(scene.arms.size(), std::nullopt);
    plan_.scene = scene.name;
    plan_.maxStep = maxStep;
    plan_.frames.push_back(first);
  }

  const PlanFrame& current() const { return plan_.frames.back(); }

  /// The configuration putting `arm`'s wrist on grasp point `grasp` of `object` at `pose`, with
  /// the wrist angle equal to the object's angle (the zero grip offset of docs/scene-format.md).
  ArmConfig holdConfig(int arm, int object, int grasp, const Pose2& pose,
                       ElbowBranch branch) const {
    const Vec2 point = transformPoint(pose, scene_.objects[object].grasps[grasp]);
    const auto q = inverseKinematics(scene_.arms[arm], point, pose.theta, branch);
    if (!q) throw std::logic_error("test plan: grasp point out of reach");
    return *q;
  }

  /// Moves the given arms together by joint interpolation (shortest arcs), densely.
  void moveArms(const std::map<int, ArmConfig>& targets) {
    const PlanFrame start = current();
    double travel = 0.0;
    for (const auto& [arm, q] : targets)
      travel = std::max(travel, maxLinkDisplacement(scene_.arms[arm], start.arms[arm], q));
    const int n = std::max(1, static_cast<int>(std::ceil(travel / step_)));
    for (int i = 1; i <= n; ++i) {
      PlanFrame f = start;
      for (const auto& [arm, q] : targets)
        f.arms[arm] = i == n ? q : interpolate(start.arms[arm], q, static_cast<double>(i) / n);
      push(std::move(f));
    }
  }

  void moveArm(int arm, const ArmConfig& target) { moveArms({{arm, target}}); }

  /// Moves the arm onto grasp point `grasp` of `object` where the object is now.
  void approach(int arm, int object, int grasp, ElbowBranch branch) {
    moveArm(arm, holdConfig(arm, object, grasp, current().objects[object], branch));
  }

  /// One frame later the arms hold the object (nothing moves), with one event at that frame.
  void grasp(int object, const std::vector<std::pair<int, int>>& armGrasps,
             EventType type = EventType::Grasp) {
    PlanFrame f = current();
    PlanEvent e;
    e.type = type;
    e.object = object;
    for (const auto& [arm, g] : armGrasps) {
      f.holding[arm] = HeldGrasp{object, g};
      e.toArms.push_back(arm);
    }
    push(std::move(f));
    e.t = current().t;
    plan_.events.push_back(e);
  }

  /// One frame later no arm holds the object, with a release event at that frame.
  void release(int object) {
    PlanFrame f = current();
    PlanEvent e;
    e.type = EventType::Release;
    e.object = object;
    for (std::size_t a = 0; a < f.holding.size(); ++a) {
      if (f.holding[a] && f.holding[a]->object == object) {
        f.holding[a].reset();
        e.fromArms.push_back(static_cast<int>(a));
      }
    }
    push(std::move(f));
    e.t = current().t;
    plan_.events.push_back(e);
  }

  /// Carries the object along the straight SE(2) line to `target` with the arms that hold it,
  /// keeping their elbow branches; `steps` > 0 forces that many frames (for sparse tests).
  void carry(int object, const Pose2& target, int steps = 0) {
    const PlanFrame start = current();
    const Pose2 from = start.objects[object];
    std::vector<std::pair<int, HeldGrasp>> holders;
    for (std::size_t a = 0; a < start.holding.size(); ++a)
      if (start.holding[a] && start.holding[a]->object == object)
        holders.emplace_back(static_cast<int>(a), *start.holding[a]);
    const double radius = boundingRadius(scene_.objects[object].polygon, Vec2::Zero());
    const double travel = (target.position() - from.position()).norm() +
                          radius * std::abs(angleDifference(from.theta, target.theta));
    int n = steps > 0 ? steps : std::max(1, static_cast<int>(std::ceil(travel / step_)));
    for (int attempt = 0; attempt < 20; ++attempt) {
      std::vector<PlanFrame> frames;
      bool dense = true;
      PlanFrame previous = start;
      for (int i = 1; i <= n; ++i) {
        PlanFrame f = start;
        const Pose2 pose = i == n ? target : interpolate(from, target, static_cast<double>(i) / n);
        f.objects[object] = pose;
        for (const auto& [arm, held] : holders)
          f.arms[arm] = holdConfig(arm, object, held.grasp, pose, branchOf(previous.arms[arm]));
        for (const auto& [arm, held] : holders) {
          const ArmPose p0 = forwardKinematics(scene_.arms[arm], previous.arms[arm]);
          const ArmPose p1 = forwardKinematics(scene_.arms[arm], f.arms[arm]);
          if ((p1.elbow - p0.elbow).norm() > step_ || (p1.wrist - p0.wrist).norm() > step_)
            dense = false;
        }
        previous = f;
        frames.push_back(std::move(f));
      }
      if (dense || steps > 0) {
        for (auto& f : frames) push(std::move(f));
        return;
      }
      n *= 2;
    }
    throw std::logic_error("test plan: cannot carry densely");
  }

  /// Every arm back to its rest configuration, plus `offset` (to break the plan on purpose).
  void rest(const ArmConfig& offset = {0, 0, 0}) {
    std::map<int, ArmConfig> targets;
    for (std::size_t a = 0; a < scene_.arms.size(); ++a) {
      ArmConfig q = scene_.arms[a].rest;
      for (int j = 0; j < 3; ++j) q[j] += offset[j];
      if (q != current().arms[a]) targets[static_cast<int>(a)] = q;
    }
    if (!targets.empty()) moveArms(targets);
  }

  Plan finish(std::vector<int> sequence) {
    Plan plan = plan_;
    plan.sequence = std::move(sequence);
    plan.makespan = plan.frames.back().t;
    plan.stats = {{"builder", "tests/sequencing/plan_builder.h"}, {"frames", plan.frames.size()}};
    return plan;
  }

 private:
  void push(PlanFrame f) {
    f.t = static_cast<double>(plan_.frames.size()) * dt_;
    plan_.frames.push_back(std::move(f));
  }

  const Scene& scene_;
  double step_;
  double dt_;
  Plan plan_;
};

// ---------------------------------------------------------------------------------------------
// The plans of the tests

/// Variations of the one-arm plan, each breaking one rule.
struct OneArmVariant {
  std::vector<Pose2> waypoints;    // carried through before the goal
  std::vector<int> waypointSteps;  // per waypoint: forced frame count (0: dense)
  Pose2 goalOffset;                // carry to goal + offset
  ArmConfig restOffset{0, 0, 0};   // return to rest + offset
};

/// tests/data/scenes/plan_one_arm.yaml: the arm takes the puck from its initial pose, carries it
/// (turning it) to its goal, releases it and returns to rest.
inline Plan oneArmPlan(const Scene& scene, double maxStep, const OneArmVariant& variant = {}) {
  PlanBuilder b(scene, maxStep);
  b.approach(0, 0, 0, ElbowBranch::Positive);
  b.grasp(0, {{0, 0}});
  for (std::size_t i = 0; i < variant.waypoints.size(); ++i)
    b.carry(0, variant.waypoints[i],
            i < variant.waypointSteps.size() ? variant.waypointSteps[i] : 0);
  const Pose2 goal = *scene.objects[0].goal;
  b.carry(0, {goal.x + variant.goalOffset.x, goal.y + variant.goalOffset.y,
              goal.theta + variant.goalOffset.theta});
  b.release(0);
  b.rest(variant.restOffset);
  return b.finish({0});
}

struct TwoArmVariant {
  bool barByLeftAlone = false;  // the two-arm bar carried by one arm
  bool armsClash = false;       // before resting, the arms reach into each other
};

/// tests/data/scenes/plan_two_arms.yaml: left moves cube_a, right moves cube_b, then both carry
/// the bar, release it and rest.
inline Plan twoArmPlan(const Scene& scene, double maxStep, const TwoArmVariant& variant = {}) {
  const int left = scene.armIndex("left"), right = scene.armIndex("right");
  const int cubeA = scene.objectIndex("cube_a"), cubeB = scene.objectIndex("cube_b");
  const int bar = scene.objectIndex("bar");
  PlanBuilder b(scene, maxStep);
  b.approach(left, cubeA, 0, ElbowBranch::Positive);
  b.grasp(cubeA, {{left, 0}});
  b.carry(cubeA, *scene.objects[cubeA].goal);
  b.release(cubeA);
  b.moveArm(left, scene.arms[left].rest);
  b.approach(right, cubeB, 0, ElbowBranch::Positive);
  b.grasp(cubeB, {{right, 0}});
  b.carry(cubeB, *scene.objects[cubeB].goal);
  b.release(cubeB);
  b.moveArm(right, scene.arms[right].rest);
  const Pose2 barAt = b.current().objects[bar];
  if (variant.barByLeftAlone) {
    b.approach(left, bar, 0, ElbowBranch::Positive);
    b.grasp(bar, {{left, 0}});
  } else {
    b.moveArms({{left, b.holdConfig(left, bar, 0, barAt, ElbowBranch::Positive)},
                {right, b.holdConfig(right, bar, 1, barAt, ElbowBranch::Negative)}});
    b.grasp(bar, {{left, 0}, {right, 1}});
  }
  b.carry(bar, *scene.objects[bar].goal);
  b.release(bar);
  if (variant.armsClash) {
    b.rest();
    b.moveArm(left, *inverseKinematics(scene.arms[left], {9.4, 6.0}, 0.0, ElbowBranch::Positive));
    b.moveArm(right, *inverseKinematics(scene.arms[right], {9.6, 6.0}, kPi, ElbowBranch::Positive));
  }
  b.rest();
  return b.finish({cubeA, cubeB, bar});
}

}  // namespace mamp::test
