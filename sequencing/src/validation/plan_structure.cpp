#include "validation/plan_structure.h"

#include <algorithm>
#include <cmath>

namespace mamp::sequencing::validation {

namespace {

bool finite(const ArmConfig& q) {
  return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]);
}

bool finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

std::string formatPose(const Pose2& p) {
  return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.theta) + "]";
}

std::string formatConfig(const ArmConfig& q) {
  return "[" + num(q[0]) + ", " + num(q[1]) + ", " + num(q[2]) + "]";
}

bool samePose(const Pose2& a, const Pose2& b, double positionTolerance, double angleTolerance) {
  return (a.position() - b.position()).norm() <= positionTolerance &&
         std::abs(angleDifference(a.theta, b.theta)) <= angleTolerance;
}

/// The problem with frame `f`, or "" when it fits the scene.
std::string frameProblem(const Scene& scene, const PlanFrame& f) {
  if (f.arms.size() != scene.arms.size() || f.holding.size() != scene.arms.size() ||
      f.objects.size() != scene.objects.size())
    return "does not have one entry per scene arm and object";
  if (!std::isfinite(f.t) ||
      !std::all_of(f.arms.begin(), f.arms.end(), [](const ArmConfig& q) { return finite(q); }) ||
      !std::all_of(f.objects.begin(), f.objects.end(), [](const Pose2& p) { return finite(p); }))
    return "holds a non-finite number";
  std::string problem;
  for (const auto& held : f.holding) {
    if (held && (held->object < 0 || held->object >= static_cast<int>(scene.objects.size()) ||
                 held->grasp < 0 ||
                 held->grasp >= static_cast<int>(scene.objects[held->object].grasps.size())))
      problem = "holds an object or grasp index out of range";
  }
  return problem;
}

}  // namespace

bool checkPlanStructure(ValidationContext& c) {
  const Plan& plan = c.plan;
  const Scene& scene = c.scene;
  const CheckPoint whole = CheckPoint::wholePlan();
  if (!std::isfinite(plan.maxStep) || plan.maxStep <= 0.0) {
    c.densityUsable = false;
    c.log.add(ViolationKind::MalformedPlan, 0.0, whole, {},
              [&] { return "max_step must be a positive number, got " + num(plan.maxStep); });
  }
  if (!std::isfinite(plan.maxJointSpeed) || plan.maxJointSpeed < 0.0)
    c.log.add(ViolationKind::MalformedPlan, 0.0, whole, {}, [&] {
      return "max_joint_speed must be a positive number (or 0: not given), got " +
             num(plan.maxJointSpeed);
    });
  if (!std::isfinite(plan.makespan))
    c.log.add(ViolationKind::MalformedPlan, 0.0, whole, {},
              [&] { return "makespan is not finite"; });
  c.eventUsable.assign(plan.events.size(), true);
  const auto badArm = [&](int a) { return a < 0 || a >= static_cast<int>(scene.arms.size()); };
  for (std::size_t i = 0; i < plan.events.size(); ++i) {
    const PlanEvent& e = plan.events[i];
    if (e.object < 0 || e.object >= static_cast<int>(scene.objects.size()) ||
        std::any_of(e.fromArms.begin(), e.fromArms.end(), badArm) ||
        std::any_of(e.toArms.begin(), e.toArms.end(), badArm) || !std::isfinite(e.t)) {
      c.eventUsable[i] = false;
      c.log.add(ViolationKind::MalformedPlan, std::isfinite(e.t) ? e.t : 0.0, whole, {}, [&] {
        return "event " + std::to_string(i) +
               " has an object or arm index out of range, or a non-finite time";
      });
    }
  }
  bool usable = true;
  for (std::size_t k = 0; k < plan.frames.size(); ++k) {
    const PlanFrame& f = plan.frames[k];
    const std::string problem = frameProblem(scene, f);
    if (problem.empty()) continue;
    usable = false;
    c.log.add(ViolationKind::MalformedPlan, std::isfinite(f.t) ? f.t : 0.0,
              CheckPoint::atFrame(static_cast<int>(k)), {},
              [&] { return "frame " + std::to_string(k) + " " + problem; });
  }
  return usable;
}

void checkSequence(ValidationContext& c) {
  std::vector<int> count(c.scene.objects.size(), 0);
  for (const int object : c.plan.sequence) {
    if (object < 0 || object >= static_cast<int>(c.scene.objects.size())) {
      c.log.add(ViolationKind::MalformedPlan, 0.0, CheckPoint::wholePlan(), {}, [&] {
        return "sequence holds object index " + std::to_string(object) + ", out of range";
      });
      continue;
    }
    ++count[object];
  }
  for (std::size_t o = 0; o < count.size(); ++o) {
    if (count[o] == 1) continue;
    c.log.add(ViolationKind::Sequence, 0.0, CheckPoint::wholePlan(),
              {c.objectName(static_cast<int>(o))}, [&] {
                return count[o] == 0 ? "the sequence does not list it"
                                     : "the sequence lists it " + std::to_string(count[o]) +
                                           " times (each object exactly once)";
              });
  }
}

void checkEventOrder(ValidationContext& c) {
  const Plan& plan = c.plan;
  for (std::size_t i = 0; i < plan.events.size(); ++i) {
    if (!c.eventUsable[i]) continue;
    const PlanEvent& e = plan.events[i];
    const std::vector<std::string> bodies = {c.objectName(e.object)};
    if (e.t < -c.timeTolerance || e.t > plan.makespan + c.timeTolerance)
      c.log.add(ViolationKind::EventOrder, e.t, CheckPoint::wholePlan(), bodies, [&] {
        return std::string(toString(e.type)) + " event " + std::to_string(i) + " at t=" + num(e.t) +
               " lies outside [0, makespan=" + num(plan.makespan) + "]";
      });
    if (i > 0 && c.eventUsable[i - 1] && e.t < plan.events[i - 1].t)
      c.log.add(ViolationKind::EventOrder, e.t, CheckPoint::wholePlan(), bodies, [&] {
        return std::string(toString(e.type)) + " event " + std::to_string(i) + " at t=" + num(e.t) +
               " comes after event " + std::to_string(i - 1) +
               " at t=" + num(plan.events[i - 1].t) + " (events must be sorted by time)";
      });
    c.sortedEvents.push_back(static_cast<int>(i));
  }
  std::stable_sort(c.sortedEvents.begin(), c.sortedEvents.end(),
                   [&](int a, int b) { return plan.events[a].t < plan.events[b].t; });
}

void checkFrameTiming(ValidationContext& c) {
  const auto& frames = c.plan.frames;
  if (frames.empty()) {
    c.log.add(ViolationKind::FrameTiming, 0.0, CheckPoint::wholePlan(), {},
              [] { return "the plan has no frames"; });
    return;
  }
  if (std::abs(frames.front().t) > c.timeTolerance)
    c.log.add(ViolationKind::FrameTiming, frames.front().t, CheckPoint::once(0), {},
              [&] { return "the first frame is at t=" + num(frames.front().t) + ", not at 0"; });
  for (std::size_t k = 1; k < frames.size(); ++k) {
    if (frames[k].t > frames[k - 1].t) continue;
    c.log.add(ViolationKind::FrameTiming, frames[k].t, CheckPoint::atFrame(static_cast<int>(k)), {},
              [&] {
                return "frame " + std::to_string(k) + " at t=" + num(frames[k].t) +
                       " is not after frame " + std::to_string(k - 1) +
                       " at t=" + num(frames[k - 1].t) + " (times must strictly increase)";
              });
  }
  if (std::abs(frames.back().t - c.plan.makespan) > c.timeTolerance)
    c.log.add(ViolationKind::FrameTiming, frames.back().t,
              CheckPoint::once(static_cast<int>(frames.size() - 1)), {}, [&] {
                return "the last frame is at t=" + num(frames.back().t) + ", but makespan is " +
                       num(c.plan.makespan);
              });
}

void checkInitialAndFinalStates(ValidationContext& c) {
  const Scene& scene = c.scene;
  const PlanFrame& first = c.plan.frames.front();
  const PlanFrame& last = c.plan.frames.back();
  const CheckPoint atFirst = CheckPoint::once(0);
  const CheckPoint atLast = CheckPoint::once(static_cast<int>(c.plan.frames.size() - 1));
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const MovableObject& object = scene.objects[o];
    if (!samePose(first.objects[o], object.initial, c.positionTolerance, c.options.angleTolerance))
      c.log.add(ViolationKind::InitialPose, first.t, atFirst, {object.name}, [&] {
        return "the first frame has it at " + formatPose(first.objects[o]) +
               ", not at its initial pose " + formatPose(object.initial);
      });
    if (!object.goal) {
      c.log.add(ViolationKind::FinalPose, last.t, atLast, {object.name},
                [] { return "the scene gives it no goal"; });
    } else if (!samePose(last.objects[o], *object.goal, c.positionTolerance,
                         c.options.angleTolerance)) {
      c.log.add(ViolationKind::FinalPose, last.t, atLast, {object.name}, [&] {
        return "the last frame has it at " + formatPose(last.objects[o]) + ", not at its goal " +
               formatPose(*object.goal);
      });
    }
  }
  for (std::size_t a = 0; a < scene.arms.size(); ++a) {
    const Arm& arm = scene.arms[a];
    bool atRest = true;
    for (int j = 0; j < 3; ++j)
      atRest = atRest &&
               std::abs(angleDifference(last.arms[a][j], arm.rest[j])) <= c.options.angleTolerance;
    if (!atRest)
      c.log.add(ViolationKind::FinalArmState, last.t, atLast, {arm.name}, [&] {
        return "the last frame has it at " + formatConfig(last.arms[a]) +
               ", not at its rest configuration " + formatConfig(arm.rest);
      });
    if (last.holding[a])
      c.log.add(ViolationKind::FinalArmState, last.t, atLast,
                {arm.name, c.objectName(last.holding[a]->object)},
                [&] { return "it still holds the object in the last frame"; });
  }
}

}  // namespace mamp::sequencing::validation
