#include "validation/hold_checks.h"

#include <algorithm>
#include <cmath>

namespace mamp::sequencing::validation {

namespace {

bool contains(const std::vector<int>& list, int value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

}  // namespace

HoldChecks::HoldChecks(ValidationContext& context)
    : c_(context), gripReference_(context.scene.arms.size(), 0.0) {}

void HoldChecks::checkFrame(int k) {
  const Scene& scene = c_.scene;
  const PlanFrame& f = c_.plan.frames[k];
  const CheckPoint where = CheckPoint::atFrame(k);
  std::vector<std::vector<int>> holders(scene.objects.size());
  for (std::size_t a = 0; a < scene.arms.size(); ++a) {
    const auto& held = f.holding[a];
    if (!held) continue;
    const int arm = static_cast<int>(a);
    holders[held->object].push_back(arm);
    const MovableObject& object = scene.objects[held->object];
    const Pose2& pose = f.objects[held->object];
    const ArmState& s = c_.armStates[k][a];
    const Vec2 point = transformPoint(pose, object.grasps[held->grasp]);
    const double offset = (s.wrist - point).norm();
    if (offset > c_.positionTolerance)
      c_.log.add(ViolationKind::WristOffGrasp, f.t, where, {c_.armName(arm), object.name}, [&] {
        return "the wrist is " + num(offset) + " away from grasp point " +
               std::to_string(held->grasp) + " at frame " + std::to_string(k) + " (tolerance " +
               num(c_.positionTolerance) + ")";
      });
    const double grip = wrapAngle(pose.theta - s.wristAngle);
    const bool holdStarts = k == 0 || c_.plan.frames[k - 1].holding[a] != held;
    if (holdStarts) {
      gripReference_[a] = grip;
    } else if (std::abs(angleDifference(gripReference_[a], grip)) > c_.options.angleTolerance) {
      c_.log.add(ViolationKind::GripRotation, f.t, where, {c_.armName(arm), object.name}, [&] {
        return "object angle minus wrist angle is " + num(grip) + " rad at frame " +
               std::to_string(k) + ", but was " + num(gripReference_[a]) +
               " when the hold began (the object turns in the grip)";
      });
    }
  }
  for (std::size_t o = 0; o < holders.size(); ++o) {
    const MovableObject& object = scene.objects[o];
    const auto& list = holders[o];
    if (list.empty()) continue;
    std::vector<std::string> bodies = {object.name};
    for (const int arm : list) bodies.push_back(c_.armName(arm));
    if (static_cast<int>(list.size()) > object.armsRequired &&
        !handoffHolds(f.t, static_cast<int>(o), list))
      c_.log.add(ViolationKind::HoldConflict, f.t, where, bodies, [&] {
        return std::to_string(list.size()) + " arms hold it at frame " + std::to_string(k) +
               ", but it takes " + std::to_string(object.armsRequired);
      });
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j)
        if (f.holding[list[i]]->grasp == f.holding[list[j]]->grasp)
          c_.log.add(ViolationKind::HoldConflict, f.t, where, bodies, [&] {
            return c_.armName(list[i]) + " and " + c_.armName(list[j]) +
                   " hold the same grasp point " + std::to_string(f.holding[list[i]]->grasp) +
                   " at frame " + std::to_string(k);
          });
  }
}

std::vector<std::pair<int, int>> HoldChecks::holdersOf(int k, int object) const {
  std::vector<std::pair<int, int>> out;
  const auto& holding = c_.plan.frames[k].holding;
  for (std::size_t a = 0; a < holding.size(); ++a)
    if (holding[a] && holding[a]->object == object)
      out.emplace_back(static_cast<int>(a), holding[a]->grasp);
  return out;
}

bool HoldChecks::moved(const Pose2& a, const Pose2& b) const {
  const double tol = c_.options.motionTolerance;
  return std::abs(a.x - b.x) > tol || std::abs(a.y - b.y) > tol ||
         std::abs(angleDifference(a.theta, b.theta)) > tol;
}

void HoldChecks::checkHoldChanges(int k) {
  const PlanFrame& f0 = c_.plan.frames[k];
  const PlanFrame& f1 = c_.plan.frames[k + 1];
  for (std::size_t a = 0; a < c_.scene.arms.size(); ++a)
    checkHoldChange(static_cast<int>(a), f0.holding[a], f1.holding[a], k, f0.t, f1.t);
}

void HoldChecks::checkMotionHeld(int k) {
  const PlanFrame& f0 = c_.plan.frames[k];
  const PlanFrame& f1 = c_.plan.frames[k + 1];
  const CheckPoint where = CheckPoint::betweenFrames(k);
  for (std::size_t o = 0; o < c_.scene.objects.size(); ++o) {
    if (!moved(f0.objects[o], f1.objects[o])) continue;
    const int object = static_cast<int>(o);
    const MovableObject& obj = c_.scene.objects[o];
    const auto before = holdersOf(k, object);
    const auto after = holdersOf(k + 1, object);
    if (before != after || before.empty()) {
      c_.log.add(ViolationKind::UnheldMotion, f0.t, where, {obj.name}, [&] {
        return before.empty() && after.empty()
                   ? "the object moves " + where.text() + " while no arm holds it"
                   : "the object moves " + where.text() + " while what holds it changes";
      });
    } else if (static_cast<int>(before.size()) > obj.armsRequired) {
      std::vector<std::string> bodies = {obj.name};
      for (const auto& [arm, grasp] : before) bodies.push_back(c_.armName(arm));
      c_.log.add(ViolationKind::HoldConflict, f0.t, where, bodies, [&] {
        return "the object moves " + where.text() + " held by " + std::to_string(before.size()) +
               " arms, but it takes " + std::to_string(obj.armsRequired) +
               " (more hold it only at a handoff, and it stays still)";
      });
    } else if (static_cast<int>(before.size()) < obj.armsRequired) {
      std::vector<std::string> bodies = {obj.name};
      for (const auto& [arm, grasp] : before) bodies.push_back(c_.armName(arm));
      c_.log.add(ViolationKind::TooFewHolders, f0.t, where, bodies, [&] {
        return "the object moves " + where.text() + " held by " + std::to_string(before.size()) +
               " arm" + (before.size() == 1 ? "" : "s") + ", but it takes " +
               std::to_string(obj.armsRequired);
      });
    }
  }
}

void HoldChecks::checkFirstHolds() {
  const PlanFrame& first = c_.plan.frames.front();
  for (std::size_t a = 0; a < c_.scene.arms.size(); ++a)
    checkHoldChange(static_cast<int>(a), std::nullopt, first.holding[a], -1, first.t, first.t);
}

bool HoldChecks::handoffHolds(double t, int object, const std::vector<int>& holders) const {
  const auto& events = c_.plan.events;
  auto it = std::lower_bound(c_.sortedEvents.begin(), c_.sortedEvents.end(), t - c_.timeTolerance,
                             [&](int e, double time) { return events[e].t < time; });
  for (; it != c_.sortedEvents.end() && events[*it].t <= t + c_.timeTolerance; ++it) {
    const PlanEvent& e = events[*it];
    if (e.type != EventType::Handoff || e.object != object) continue;
    if (std::all_of(holders.begin(), holders.end(),
                    [&](int arm) { return contains(e.fromArms, arm) || contains(e.toArms, arm); }))
      return true;
  }
  return false;
}

bool HoldChecks::hasEvent(double ta, double tb, int object, int arm, bool lettingGo) const {
  const auto& events = c_.plan.events;
  const double lo = std::min(ta, tb) - c_.timeTolerance;
  const double hi = std::max(ta, tb) + c_.timeTolerance;
  auto it = std::lower_bound(c_.sortedEvents.begin(), c_.sortedEvents.end(), lo,
                             [&](int e, double t) { return events[e].t < t; });
  for (; it != c_.sortedEvents.end() && events[*it].t <= hi; ++it) {
    const PlanEvent& e = events[*it];
    if (e.object != object) continue;
    if (lettingGo && e.type != EventType::Grasp && contains(e.fromArms, arm)) return true;
    if (!lettingGo && e.type != EventType::Release && contains(e.toArms, arm)) return true;
  }
  return false;
}

void HoldChecks::checkHoldChange(int arm, const std::optional<HeldGrasp>& before,
                                 const std::optional<HeldGrasp>& after, int k, double ta,
                                 double tb) {
  if (before == after) return;
  const std::string interval =
      k < 0 ? "in the first frame"
            : "between frames " + std::to_string(k) + " and " + std::to_string(k + 1);
  const CheckPoint where = k < 0 ? CheckPoint::once(0) : CheckPoint::betweenFrames(k);
  const std::string timeRange = "t=" + num(ta) + (k < 0 ? "" : " .. " + num(tb));
  if (before && !hasEvent(ta, tb, before->object, arm, true))
    c_.log.add(ViolationKind::MissingEvent, ta, where,
               {c_.armName(arm), c_.objectName(before->object)}, [&] {
                 return "the arm lets go of grasp point " + std::to_string(before->grasp) + " " +
                        interval + " with no release, handoff, swap or regrasp event at " +
                        timeRange + " listing it in \"from\"";
               });
  if (after && !hasEvent(ta, tb, after->object, arm, false))
    c_.log.add(ViolationKind::MissingEvent, ta, where,
               {c_.armName(arm), c_.objectName(after->object)}, [&] {
                 return "the arm takes hold of grasp point " + std::to_string(after->grasp) + " " +
                        interval + " with no grasp, handoff, swap or regrasp event at " +
                        timeRange + " listing it in \"to\"";
               });
}

}  // namespace mamp::sequencing::validation
