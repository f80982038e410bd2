#include "mamp/sequencing/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/exact_geometry.h"

namespace mamp::sequencing {

namespace {

constexpr const char* kKindNames[kViolationKindCount] = {"malformed plan",
                                                         "sequence",
                                                         "frame timing",
                                                         "event order",
                                                         "initial pose",
                                                         "final pose",
                                                         "final arm state",
                                                         "outside workspace",
                                                         "object-obstacle collision",
                                                         "object-object collision",
                                                         "arm-arm collision",
                                                         "wrist off grasp",
                                                         "grip rotation",
                                                         "unheld motion",
                                                         "too few holders",
                                                         "hold conflict",
                                                         "frame density",
                                                         "joint speed",
                                                         "missing event"};

static_assert(static_cast<std::size_t>(ViolationKind::MissingEvent) + 1 == kViolationKindCount);

std::string num(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += separator;
    out += parts[i];
  }
  return out;
}

std::string formatPose(const Pose2& p) {
  return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.theta) + "]";
}

std::string formatConfig(const ArmConfig& q) {
  return "[" + num(q[0]) + ", " + num(q[1]) + ", " + num(q[2]) + "]";
}

/// An arm at one checked state: the points that bound its links' motion, and its capsules.
struct ArmState {
  Vec2 elbow;
  Vec2 wrist;
  double wristAngle = 0.0;
  std::array<Capsule, 2> links;
  std::array<Aabb2, 2> linkBoxes;
  Aabb2 box;
};

/// An object at one checked state: its polygon in the world frame and that polygon's box.
struct ObjectState {
  Polygon world;
  Aabb2 box;
};

ArmState makeArmState(const Arm& arm, const ArmConfig& q) {
  const ArmPose pose = forwardKinematics(arm, q);
  ArmState s;
  s.elbow = pose.elbow;
  s.wrist = pose.wrist;
  s.wristAngle = pose.wristAngle;
  const double radius = 0.5 * arm.linkWidth;
  s.links = {Capsule{pose.base, pose.elbow, radius}, Capsule{pose.elbow, pose.wrist, radius}};
  s.linkBoxes = {s.links[0].bounds(), s.links[1].bounds()};
  s.box = s.linkBoxes[0];
  s.box.expand(s.linkBoxes[1]);
  return s;
}

ObjectState makeObjectState(const MovableObject& object, const Pose2& pose) {
  ObjectState s;
  s.world = transformed(object.polygon, pose);
  s.box = boundingBox(s.world);
  return s;
}

bool finite(const ArmConfig& q) {
  return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]);
}

bool finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

bool contains(const std::vector<int>& list, int value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

/// Where a check happened, for messages: at a frame, or between a frame and the next.
struct Where {
  int frame = 0;
  bool between = false;

  std::string text() const {
    return between ? "between frames " + std::to_string(frame) + " and " + std::to_string(frame + 1)
                   : "at frame " + std::to_string(frame);
  }
};

class Validator {
 public:
  Validator(const Scene& scene, const Plan& plan, const ValidationOptions& options)
      : scene_(scene), plan_(plan), options_(options) {
    const double size = std::max(scene.workspace.width(), scene.workspace.height());
    positionTolerance_ = options.positionTolerance * (std::isfinite(size) && size > 0 ? size : 1.0);
    timeTolerance_ =
        options.motionTolerance * std::max(1.0, std::isfinite(plan.makespan) ? plan.makespan : 1.0);
    for (const auto& obstacle : scene.obstacles)
      obstacleBoxes_.push_back(boundingBox(obstacle.polygon));
    for (const auto& object : scene.objects)
      objectRadii_.push_back(boundingRadius(object.polygon, Vec2::Zero()));
    // Between frames, states are checked at a resolution of the validator's own: never coarser
    // than the scene's default step (1 % of the workspace's shorter side), whatever max_step the
    // plan declares, so a sparse plan cannot hide a collision behind a large max_step.
    const double shorter = std::min(scene.workspace.width(), scene.workspace.height());
    sampleStep_ = plan.maxStep;
    if (std::isfinite(shorter) && shorter > 0.0)
      sampleStep_ = std::min(sampleStep_, kDefaultStepFraction * shorter);
  }

  ValidationReport run() {
    const bool framesUsable = checkStructure();
    checkSequence();
    checkEvents();
    checkTiming();
    if (framesUsable && !plan_.frames.empty()) {
      computeFrameStates();
      checkInitialAndFinal();
      gripReference_.assign(scene_.arms.size(), 0.0);
      for (std::size_t k = 0; k < plan_.frames.size(); ++k) {
        checkFrame(static_cast<int>(k));
        if (k + 1 < plan_.frames.size()) checkInterval(static_cast<int>(k));
      }
      checkFirstHolds();
    }
    return finish();
  }

 private:
  // -------------------------------------------------------------------------------------------
  // Recording violations. Consecutive occurrences (same kind and bodies, at adjacent frames or
  // intervals) are merged into one violation that records when it was last seen.

  template <typename Message>
  void add(ViolationKind kind, double t, int frame, long step, std::vector<std::string> bodies,
           Message&& message) {
    std::string key;
    if (step >= 0) {
      key = std::to_string(static_cast<int>(kind)) + "\x1f" + join(bodies, "\x1f");
      const auto it = open_.find(key);
      if (it != open_.end() && step <= it->second.second + 2) {
        Violation& v = violations_[it->second.first];
        v.tEnd = std::max(v.tEnd, t);
        ++v.occurrences;
        it->second.second = std::max(it->second.second, step);
        return;
      }
    }
    Violation v;
    v.t = t;
    v.tEnd = t;
    v.kind = kind;
    v.bodies = std::move(bodies);
    v.message = message();
    v.frame = frame;
    violations_.push_back(std::move(v));
    if (step >= 0) open_[key] = {violations_.size() - 1, step};
  }

  ValidationReport finish() {
    std::stable_sort(violations_.begin(), violations_.end(),
                     [](const Violation& a, const Violation& b) { return a.t < b.t; });
    ValidationReport report;
    report.total = violations_.size();
    for (const auto& v : violations_) ++report.perKind[static_cast<std::size_t>(v.kind)];
    if (options_.maxViolations > 0 && violations_.size() > options_.maxViolations)
      violations_.resize(options_.maxViolations);
    report.violations = std::move(violations_);
    report.framesChecked = framesChecked_;
    report.statesChecked = statesChecked_;
    return report;
  }

  const std::string& armName(int arm) const { return scene_.arms[arm].name; }
  const std::string& objectName(int object) const { return scene_.objects[object].name; }
  double frameTime(int k) const { return plan_.frames[k].t; }

  // -------------------------------------------------------------------------------------------
  // Whole-plan checks

  /// The plan fits the scene: one entry per arm and object in every frame, valid indices, finite
  /// numbers. Returns false when the frames cannot be checked further.
  bool checkStructure() {
    if (!std::isfinite(plan_.maxStep) || plan_.maxStep <= 0.0) {
      densityUsable_ = false;
      add(ViolationKind::MalformedPlan, 0.0, -1, -1, {},
          [&] { return "max_step must be a positive number, got " + num(plan_.maxStep); });
    }
    if (!std::isfinite(plan_.maxJointSpeed) || plan_.maxJointSpeed < 0.0)
      add(ViolationKind::MalformedPlan, 0.0, -1, -1, {}, [&] {
        return "max_joint_speed must be a positive number (or 0: not given), got " +
               num(plan_.maxJointSpeed);
      });
    if (!std::isfinite(plan_.makespan))
      add(ViolationKind::MalformedPlan, 0.0, -1, -1, {}, [&] { return "makespan is not finite"; });
    eventUsable_.assign(plan_.events.size(), true);
    for (std::size_t i = 0; i < plan_.events.size(); ++i) {
      const PlanEvent& e = plan_.events[i];
      const auto badArm = [&](int a) { return a < 0 || a >= static_cast<int>(scene_.arms.size()); };
      if (e.object < 0 || e.object >= static_cast<int>(scene_.objects.size()) ||
          std::any_of(e.fromArms.begin(), e.fromArms.end(), badArm) ||
          std::any_of(e.toArms.begin(), e.toArms.end(), badArm) || !std::isfinite(e.t)) {
        eventUsable_[i] = false;
        add(ViolationKind::MalformedPlan, std::isfinite(e.t) ? e.t : 0.0, -1, -1, {}, [&] {
          return "event " + std::to_string(i) +
                 " has an object or arm index out of range, or a non-finite time";
        });
      }
    }
    bool usable = true;
    for (std::size_t k = 0; k < plan_.frames.size(); ++k) {
      const PlanFrame& f = plan_.frames[k];
      std::string problem;
      if (f.arms.size() != scene_.arms.size() || f.holding.size() != scene_.arms.size() ||
          f.objects.size() != scene_.objects.size()) {
        problem = "does not have one entry per scene arm and object";
      } else if (!std::isfinite(f.t) ||
                 !std::all_of(f.arms.begin(), f.arms.end(),
                              [](const ArmConfig& q) { return finite(q); }) ||
                 !std::all_of(f.objects.begin(), f.objects.end(),
                              [](const Pose2& p) { return finite(p); })) {
        problem = "holds a non-finite number";
      } else {
        for (const auto& held : f.holding) {
          if (held && (held->object < 0 ||
                       held->object >= static_cast<int>(scene_.objects.size()) || held->grasp < 0 ||
                       held->grasp >= static_cast<int>(scene_.objects[held->object].grasps.size())))
            problem = "holds an object or grasp index out of range";
        }
      }
      if (!problem.empty()) {
        usable = false;
        add(ViolationKind::MalformedPlan, std::isfinite(f.t) ? f.t : 0.0, static_cast<int>(k),
            static_cast<long>(2 * k), {},
            [&] { return "frame " + std::to_string(k) + " " + problem; });
      }
    }
    return usable;
  }

  void checkSequence() {
    std::vector<int> count(scene_.objects.size(), 0);
    for (const int object : plan_.sequence) {
      if (object < 0 || object >= static_cast<int>(scene_.objects.size())) {
        add(ViolationKind::MalformedPlan, 0.0, -1, -1, {}, [&] {
          return "sequence holds object index " + std::to_string(object) + ", out of range";
        });
        continue;
      }
      ++count[object];
    }
    for (std::size_t o = 0; o < count.size(); ++o) {
      if (count[o] == 1) continue;
      add(ViolationKind::Sequence, 0.0, -1, -1, {objectName(static_cast<int>(o))}, [&] {
        return count[o] == 0 ? "the sequence does not list it"
                             : "the sequence lists it " + std::to_string(count[o]) +
                                   " times (each object exactly once)";
      });
    }
  }

  void checkEvents() {
    for (std::size_t i = 0; i < plan_.events.size(); ++i) {
      if (!eventUsable_[i]) continue;
      const PlanEvent& e = plan_.events[i];
      const std::vector<std::string> bodies = {objectName(e.object)};
      if (e.t < -timeTolerance_ || e.t > plan_.makespan + timeTolerance_)
        add(ViolationKind::EventOrder, e.t, -1, -1, bodies, [&] {
          return std::string(toString(e.type)) + " event " + std::to_string(i) +
                 " at t=" + num(e.t) + " lies outside [0, makespan=" + num(plan_.makespan) + "]";
        });
      if (i > 0 && eventUsable_[i - 1] && e.t < plan_.events[i - 1].t)
        add(ViolationKind::EventOrder, e.t, -1, -1, bodies, [&] {
          return std::string(toString(e.type)) + " event " + std::to_string(i) +
                 " at t=" + num(e.t) + " comes after event " + std::to_string(i - 1) +
                 " at t=" + num(plan_.events[i - 1].t) + " (events must be sorted by time)";
        });
      if (eventUsable_[i]) sortedEvents_.push_back(static_cast<int>(i));
    }
    std::stable_sort(sortedEvents_.begin(), sortedEvents_.end(),
                     [&](int a, int b) { return plan_.events[a].t < plan_.events[b].t; });
  }

  void checkTiming() {
    const auto& frames = plan_.frames;
    if (frames.empty()) {
      add(ViolationKind::FrameTiming, 0.0, -1, -1, {}, [] { return "the plan has no frames"; });
      return;
    }
    if (std::abs(frames.front().t) > timeTolerance_)
      add(ViolationKind::FrameTiming, frames.front().t, 0, -1, {},
          [&] { return "the first frame is at t=" + num(frames.front().t) + ", not at 0"; });
    for (std::size_t k = 1; k < frames.size(); ++k) {
      if (frames[k].t > frames[k - 1].t) continue;
      add(ViolationKind::FrameTiming, frames[k].t, static_cast<int>(k), static_cast<long>(2 * k),
          {}, [&] {
            return "frame " + std::to_string(k) + " at t=" + num(frames[k].t) +
                   " is not after frame " + std::to_string(k - 1) +
                   " at t=" + num(frames[k - 1].t) + " (times must strictly increase)";
          });
    }
    if (std::abs(frames.back().t - plan_.makespan) > timeTolerance_)
      add(ViolationKind::FrameTiming, frames.back().t, static_cast<int>(frames.size() - 1), -1, {},
          [&] {
            return "the last frame is at t=" + num(frames.back().t) + ", but makespan is " +
                   num(plan_.makespan);
          });
  }

  void computeFrameStates() {
    const std::size_t n = plan_.frames.size();
    armStates_.resize(n);
    objectStates_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const PlanFrame& f = plan_.frames[k];
      armStates_[k].reserve(scene_.arms.size());
      for (std::size_t a = 0; a < scene_.arms.size(); ++a)
        armStates_[k].push_back(makeArmState(scene_.arms[a], f.arms[a]));
      objectStates_[k].reserve(scene_.objects.size());
      for (std::size_t o = 0; o < scene_.objects.size(); ++o)
        objectStates_[k].push_back(makeObjectState(scene_.objects[o], f.objects[o]));
    }
  }

  bool samePose(const Pose2& a, const Pose2& b, double positionTolerance,
                double angleTolerance) const {
    return (a.position() - b.position()).norm() <= positionTolerance &&
           std::abs(angleDifference(a.theta, b.theta)) <= angleTolerance;
  }

  void checkInitialAndFinal() {
    const PlanFrame& first = plan_.frames.front();
    const PlanFrame& last = plan_.frames.back();
    const int lastIndex = static_cast<int>(plan_.frames.size() - 1);
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      const MovableObject& object = scene_.objects[o];
      if (!samePose(first.objects[o], object.initial, positionTolerance_, options_.angleTolerance))
        add(ViolationKind::InitialPose, first.t, 0, -1, {object.name}, [&] {
          return "the first frame has it at " + formatPose(first.objects[o]) +
                 ", not at its initial pose " + formatPose(object.initial);
        });
      if (!object.goal) {
        add(ViolationKind::FinalPose, last.t, lastIndex, -1, {object.name},
            [] { return "the scene gives it no goal"; });
      } else if (!samePose(last.objects[o], *object.goal, positionTolerance_,
                           options_.angleTolerance)) {
        add(ViolationKind::FinalPose, last.t, lastIndex, -1, {object.name}, [&] {
          return "the last frame has it at " + formatPose(last.objects[o]) + ", not at its goal " +
                 formatPose(*object.goal);
        });
      }
    }
    for (std::size_t a = 0; a < scene_.arms.size(); ++a) {
      const Arm& arm = scene_.arms[a];
      bool atRest = true;
      for (int j = 0; j < 3; ++j)
        atRest = atRest &&
                 std::abs(angleDifference(last.arms[a][j], arm.rest[j])) <= options_.angleTolerance;
      if (!atRest)
        add(ViolationKind::FinalArmState, last.t, lastIndex, -1, {arm.name}, [&] {
          return "the last frame has it at " + formatConfig(last.arms[a]) +
                 ", not at its rest configuration " + formatConfig(arm.rest);
        });
      if (last.holding[a])
        add(ViolationKind::FinalArmState, last.t, lastIndex, -1,
            {arm.name, objectName(last.holding[a]->object)},
            [&] { return "it still holds the object in the last frame"; });
    }
  }

  // -------------------------------------------------------------------------------------------
  // Geometry at one state (a frame, or an interpolated state between two)

  /// `movingObjects` / `movingArms` (null: everything) restrict the checks to what may have
  /// changed since the last checked state.
  void checkGeometry(double t, const Where& where, const std::vector<const ObjectState*>& objects,
                     const std::vector<const ArmState*>& arms,
                     const std::vector<char>* movingObjects, const std::vector<char>* movingArms) {
    const long step = 2L * where.frame + (where.between ? 1 : 0);
    const auto moving = [](const std::vector<char>* mask, std::size_t i) {
      return !mask || (*mask)[i];
    };
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (!moving(movingObjects, o)) continue;
      const ObjectState& s = *objects[o];
      if (!scene_.workspace.contains(s.box) && !exact::polygonWithinBox(s.world, scene_.workspace))
        add(ViolationKind::OutsideWorkspace, t, where.frame, step,
            {objectName(static_cast<int>(o))}, [&] {
              return "it extends outside the workspace " + where.text() + " (its extent: x " +
                     num(s.box.min.x()) + " .. " + num(s.box.max.x()) + ", y " +
                     num(s.box.min.y()) + " .. " + num(s.box.max.y()) + ")";
            });
      for (std::size_t b = 0; b < scene_.obstacles.size(); ++b) {
        if (!s.box.overlaps(obstacleBoxes_[b])) continue;
        if (!exact::polygonsIntersect(s.world, scene_.obstacles[b].polygon)) continue;
        add(ViolationKind::ObjectObstacleCollision, t, where.frame, step,
            {objectName(static_cast<int>(o)), scene_.obstacles[b].name},
            [&] { return "the object touches or overlaps the obstacle " + where.text(); });
      }
    }
    for (std::size_t i = 0; i < objects.size(); ++i) {
      for (std::size_t j = i + 1; j < objects.size(); ++j) {
        if (!moving(movingObjects, i) && !moving(movingObjects, j)) continue;
        if (!objects[i]->box.overlaps(objects[j]->box)) continue;
        if (!exact::polygonsIntersect(objects[i]->world, objects[j]->world)) continue;
        add(ViolationKind::ObjectObjectCollision, t, where.frame, step,
            {objectName(static_cast<int>(i)), objectName(static_cast<int>(j))},
            [&] { return "the objects touch or overlap " + where.text(); });
      }
    }
    for (std::size_t a = 0; a < arms.size(); ++a) {
      for (std::size_t b = a + 1; b < arms.size(); ++b) {
        if (!moving(movingArms, a) && !moving(movingArms, b)) continue;
        if (!arms[a]->box.overlaps(arms[b]->box)) continue;
        checkArmPair(t, where, step, static_cast<int>(a), *arms[a], static_cast<int>(b), *arms[b]);
      }
    }
  }

  void checkArmPair(double t, const Where& where, long step, int a, const ArmState& sa, int b,
                    const ArmState& sb) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        if (!sa.linkBoxes[i].overlaps(sb.linkBoxes[j])) continue;
        if (!exact::capsulesIntersect(sa.links[i], sb.links[j])) continue;
        add(ViolationKind::ArmArmCollision, t, where.frame, step, {armName(a), armName(b)}, [&] {
          const Capsule& ca = sa.links[i];
          const Capsule& cb = sb.links[j];
          const double d = exact::segmentDistance(ca.a, ca.b, cb.a, cb.b);
          return "link " + std::to_string(i + 1) + " of " + armName(a) + " and link " +
                 std::to_string(j + 1) + " of " + armName(b) + " overlap " + where.text() +
                 " (axis distance " + num(d) + " <= " + num(ca.radius + cb.radius) + ")";
        });
        return;  // one report per pair and state
      }
    }
  }

  // -------------------------------------------------------------------------------------------
  // Per frame

  void checkFrame(int k) {
    ++framesChecked_;
    ++statesChecked_;
    const PlanFrame& f = plan_.frames[k];
    const Where where{k, false};
    std::vector<const ObjectState*> objects;
    for (const auto& s : objectStates_[k]) objects.push_back(&s);
    std::vector<const ArmState*> arms;
    for (const auto& s : armStates_[k]) arms.push_back(&s);
    checkGeometry(f.t, where, objects, arms, nullptr, nullptr);
    checkHolding(k);
  }

  void checkHolding(int k) {
    const PlanFrame& f = plan_.frames[k];
    const long step = 2L * k;
    std::vector<std::vector<int>> holders(scene_.objects.size());
    for (std::size_t a = 0; a < scene_.arms.size(); ++a) {
      const auto& held = f.holding[a];
      if (!held) continue;
      const int arm = static_cast<int>(a);
      holders[held->object].push_back(arm);
      const MovableObject& object = scene_.objects[held->object];
      const Pose2& pose = f.objects[held->object];
      const ArmState& s = armStates_[k][a];
      const Vec2 point = transformPoint(pose, object.grasps[held->grasp]);
      const double offset = (s.wrist - point).norm();
      if (offset > positionTolerance_)
        add(ViolationKind::WristOffGrasp, f.t, k, step, {armName(arm), object.name}, [&] {
          return "the wrist is " + num(offset) + " away from grasp point " +
                 std::to_string(held->grasp) + " at frame " + std::to_string(k) + " (tolerance " +
                 num(positionTolerance_) + ")";
        });
      const double grip = wrapAngle(pose.theta - s.wristAngle);
      const bool holdStarts = k == 0 || plan_.frames[k - 1].holding[a] != held;
      if (holdStarts) {
        gripReference_[a] = grip;
      } else if (std::abs(angleDifference(gripReference_[a], grip)) > options_.angleTolerance) {
        add(ViolationKind::GripRotation, f.t, k, step, {armName(arm), object.name}, [&] {
          return "object angle minus wrist angle is " + num(grip) + " rad at frame " +
                 std::to_string(k) + ", but was " + num(gripReference_[a]) +
                 " when the hold began (the object turns in the grip)";
        });
      }
    }
    for (std::size_t o = 0; o < holders.size(); ++o) {
      const MovableObject& object = scene_.objects[o];
      const auto& list = holders[o];
      if (list.empty()) continue;
      std::vector<std::string> bodies = {object.name};
      for (const int arm : list) bodies.push_back(armName(arm));
      if (static_cast<int>(list.size()) > object.armsRequired)
        add(ViolationKind::HoldConflict, f.t, k, step, bodies, [&] {
          return std::to_string(list.size()) + " arms hold it at frame " + std::to_string(k) +
                 ", but it takes " + std::to_string(object.armsRequired);
        });
      for (std::size_t i = 0; i < list.size(); ++i)
        for (std::size_t j = i + 1; j < list.size(); ++j)
          if (f.holding[list[i]]->grasp == f.holding[list[j]]->grasp)
            add(ViolationKind::HoldConflict, f.t, k, step, bodies, [&] {
              return armName(list[i]) + " and " + armName(list[j]) + " hold the same grasp point " +
                     std::to_string(f.holding[list[i]]->grasp) + " at frame " + std::to_string(k);
            });
    }
  }

  // -------------------------------------------------------------------------------------------
  // Per interval between frame k and frame k + 1

  /// The (arm, grasp) pairs holding `object` in frame k, in arm order.
  std::vector<std::pair<int, int>> holdersOf(int k, int object) const {
    std::vector<std::pair<int, int>> out;
    const auto& holding = plan_.frames[k].holding;
    for (std::size_t a = 0; a < holding.size(); ++a)
      if (holding[a] && holding[a]->object == object)
        out.emplace_back(static_cast<int>(a), holding[a]->grasp);
    return out;
  }

  bool moved(const Pose2& a, const Pose2& b) const {
    const double tol = options_.motionTolerance;
    return std::abs(a.x - b.x) > tol || std::abs(a.y - b.y) > tol ||
           std::abs(angleDifference(a.theta, b.theta)) > tol;
  }

  void checkInterval(int k) {
    const PlanFrame& f0 = plan_.frames[k];
    const PlanFrame& f1 = plan_.frames[k + 1];
    const long step = 2L * k + 1;
    const Where where{k, true};

    // Objects move only when held, throughout, by as many arms as they take.
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      if (!moved(f0.objects[o], f1.objects[o])) continue;
      const int object = static_cast<int>(o);
      const MovableObject& obj = scene_.objects[o];
      const auto before = holdersOf(k, object);
      const auto after = holdersOf(k + 1, object);
      if (before != after || before.empty()) {
        add(ViolationKind::UnheldMotion, f0.t, k, step, {obj.name}, [&] {
          return before.empty() && after.empty()
                     ? "the object moves " + where.text() + " while no arm holds it"
                     : "the object moves " + where.text() + " while what holds it changes";
        });
      } else if (static_cast<int>(before.size()) < obj.armsRequired) {
        std::vector<std::string> bodies = {obj.name};
        for (const auto& [arm, grasp] : before) bodies.push_back(armName(arm));
        add(ViolationKind::TooFewHolders, f0.t, k, step, bodies, [&] {
          return "the object moves " + where.text() + " held by " + std::to_string(before.size()) +
                 " arm" + (before.size() == 1 ? "" : "s") + ", but it takes " +
                 std::to_string(obj.armsRequired);
        });
      }
    }

    // Frame density: the joints bound every link point, the vertices every object point.
    if (densityUsable_) {
      const double limit = plan_.maxStep + options_.stepSlack;
      for (std::size_t a = 0; a < scene_.arms.size(); ++a) {
        const ArmState& s0 = armStates_[k][a];
        const ArmState& s1 = armStates_[k + 1][a];
        const double d = std::max((s1.elbow - s0.elbow).norm(), (s1.wrist - s0.wrist).norm());
        if (d > limit)
          add(ViolationKind::FrameDensity, f0.t, k, step, {armName(static_cast<int>(a))}, [&] {
            return "its links move up to " + num(d) + " " + where.text() + " (max_step " +
                   num(plan_.maxStep) + ")";
          });
      }
      for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
        const auto& v0 = objectStates_[k][o].world.vertices;
        const auto& v1 = objectStates_[k + 1][o].world.vertices;
        double d = 0.0;
        for (std::size_t i = 0; i < v0.size(); ++i) d = std::max(d, (v1[i] - v0[i]).norm());
        if (d > limit)
          add(ViolationKind::FrameDensity, f0.t, k, step, {objectName(static_cast<int>(o))}, [&] {
            return "it moves up to " + num(d) + " " + where.text() + " (max_step " +
                   num(plan_.maxStep) + ")";
          });
      }
    }

    if (plan_.maxJointSpeed > 0.0) checkJointSpeed(k);

    // Every change of what an arm holds comes with an event naming the arm.
    for (std::size_t a = 0; a < scene_.arms.size(); ++a)
      checkHoldChange(static_cast<int>(a), f0.holding[a], f1.holding[a], k, f0.t, f1.t);

    checkBetween(k);
  }

  /// No joint turns faster than the plan's max_joint_speed between frames k and k + 1 (arms move
  /// by joint interpolation there, so the chord is the speed). The allowance covers rounding:
  /// relative speedSlack, plus a few ulps of the frame times (frames may be 1e-9 s apart).
  void checkJointSpeed(int k) {
    const PlanFrame& f0 = plan_.frames[k];
    const PlanFrame& f1 = plan_.frames[k + 1];
    const double dt = f1.t - f0.t;
    if (!(dt > 0.0)) return;  // reported as frame timing
    const double v = plan_.maxJointSpeed;
    const double eps = std::numeric_limits<double>::epsilon();
    const double timeRounding = 16.0 * eps * std::max({1.0, std::abs(f0.t), std::abs(f1.t)});
    const double limit = v * (dt + timeRounding) * (1.0 + options_.speedSlack) + 16.0 * eps;
    for (std::size_t a = 0; a < scene_.arms.size(); ++a) {
      for (int j = 0; j < 3; ++j) {
        const double turn = std::abs(angleDifference(f0.arms[a][j], f1.arms[a][j]));
        if (turn <= limit) continue;
        add(ViolationKind::JointSpeed, f0.t, k, 2L * k + 1, {armName(static_cast<int>(a))}, [&] {
          std::ostringstream speed;
          speed << std::setprecision(10) << turn / dt;
          return "joint " + std::to_string(j + 1) + " turns at " + speed.str() +
                 " rad/s between frames " + std::to_string(k) + " and " + std::to_string(k + 1) +
                 " (max_joint_speed " + num(v) + ")";
        });
        break;  // one report per arm and interval
      }
    }
  }

  /// Holds in the first frame are changes from holding nothing before the plan starts.
  void checkFirstHolds() {
    const PlanFrame& first = plan_.frames.front();
    for (std::size_t a = 0; a < scene_.arms.size(); ++a)
      checkHoldChange(static_cast<int>(a), std::nullopt, first.holding[a], -1, first.t, first.t);
  }

  bool hasEvent(double ta, double tb, int object, int arm, bool lettingGo) const {
    const double lo = std::min(ta, tb) - timeTolerance_;
    const double hi = std::max(ta, tb) + timeTolerance_;
    auto it = std::lower_bound(sortedEvents_.begin(), sortedEvents_.end(), lo,
                               [&](int e, double t) { return plan_.events[e].t < t; });
    for (; it != sortedEvents_.end() && plan_.events[*it].t <= hi; ++it) {
      const PlanEvent& e = plan_.events[*it];
      if (e.object != object) continue;
      if (lettingGo && e.type != EventType::Grasp && contains(e.fromArms, arm)) return true;
      if (!lettingGo && e.type != EventType::Release && contains(e.toArms, arm)) return true;
    }
    return false;
  }

  void checkHoldChange(int arm, const std::optional<HeldGrasp>& before,
                       const std::optional<HeldGrasp>& after, int k, double ta, double tb) {
    if (before == after) return;
    const std::string interval =
        k < 0 ? "in the first frame"
              : "between frames " + std::to_string(k) + " and " + std::to_string(k + 1);
    const int frame = std::max(k, 0);
    const long step = k < 0 ? -1 : 2L * k + 1;
    const std::string timeRange = "t=" + num(ta) + (k < 0 ? "" : " .. " + num(tb));
    if (before && !hasEvent(ta, tb, before->object, arm, true))
      add(ViolationKind::MissingEvent, ta, frame, step, {armName(arm), objectName(before->object)},
          [&] {
            return "the arm lets go of grasp point " + std::to_string(before->grasp) + " " +
                   interval + " with no release, handoff, swap or regrasp event at " + timeRange +
                   " listing it in \"from\"";
          });
    if (after && !hasEvent(ta, tb, after->object, arm, false))
      add(ViolationKind::MissingEvent, ta, frame, step, {armName(arm), objectName(after->object)},
          [&] {
            return "the arm takes hold of grasp point " + std::to_string(after->grasp) + " " +
                   interval + " with no grasp, handoff, swap or regrasp event at " + timeRange +
                   " listing it in \"to\"";
          });
  }

  /// The interpolated states strictly between frames k and k + 1, at sub-steps small enough that
  /// nothing moves more than substepFraction * min(max_step, the scene's default step) from one
  /// checked state to the next, however far things move between the two frames.
  void checkBetween(int k) {
    if (!densityUsable_) return;
    const PlanFrame& f0 = plan_.frames[k];
    const PlanFrame& f1 = plan_.frames[k + 1];
    std::vector<char> movingArms(scene_.arms.size(), 0), movingObjects(scene_.objects.size(), 0);
    double travel = 0.0;  // bound on how far any point travels along the interpolation
    bool any = false;
    for (std::size_t a = 0; a < scene_.arms.size(); ++a) {
      if (f0.arms[a] == f1.arms[a]) continue;
      movingArms[a] = 1;
      any = true;
      travel = std::max(travel, maxLinkDisplacement(scene_.arms[a], f0.arms[a], f1.arms[a]));
    }
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      const Pose2& p0 = f0.objects[o];
      const Pose2& p1 = f1.objects[o];
      if (p0.x == p1.x && p0.y == p1.y && p0.theta == p1.theta) continue;
      movingObjects[o] = 1;
      any = true;
      travel =
          std::max(travel, (p1.position() - p0.position()).norm() +
                               objectRadii_[o] * std::abs(angleDifference(p0.theta, p1.theta)));
    }
    if (!any) return;
    const double resolution = options_.substepFraction * sampleStep_;
    const double wanted = std::ceil(travel / resolution);
    const int n =
        static_cast<int>(std::clamp(wanted, 1.0, static_cast<double>(options_.maxSubsteps)));
    if (n <= 1) return;

    std::vector<ObjectState> objectScratch(scene_.objects.size());
    std::vector<ArmState> armScratch(scene_.arms.size());
    std::vector<const ObjectState*> objects(scene_.objects.size());
    std::vector<const ArmState*> arms(scene_.arms.size());
    for (std::size_t o = 0; o < objects.size(); ++o)
      objects[o] = movingObjects[o] ? &objectScratch[o] : &objectStates_[k][o];
    for (std::size_t a = 0; a < arms.size(); ++a)
      arms[a] = movingArms[a] ? &armScratch[a] : &armStates_[k][a];
    const Where where{k, true};
    for (int i = 1; i < n; ++i) {
      const double s = static_cast<double>(i) / n;
      for (std::size_t o = 0; o < objects.size(); ++o)
        if (movingObjects[o])
          objectScratch[o] =
              makeObjectState(scene_.objects[o], interpolate(f0.objects[o], f1.objects[o], s));
      for (std::size_t a = 0; a < arms.size(); ++a)
        if (movingArms[a])
          armScratch[a] = makeArmState(scene_.arms[a], interpolate(f0.arms[a], f1.arms[a], s));
      ++statesChecked_;
      checkGeometry(f0.t + s * (f1.t - f0.t), where, objects, arms, &movingObjects, &movingArms);
    }
  }

  static constexpr double kDefaultStepFraction = 0.01;  // of the workspace's shorter side

  const Scene& scene_;
  const Plan& plan_;
  const ValidationOptions& options_;
  double sampleStep_ = 0.0;  // between frames: checked states at most substepFraction * this apart
  double positionTolerance_ = 0.0;
  double timeTolerance_ = 0.0;
  bool densityUsable_ = true;
  std::vector<Aabb2> obstacleBoxes_;
  std::vector<double> objectRadii_;  // around each object's frame origin
  std::vector<char> eventUsable_;
  std::vector<int> sortedEvents_;  // indices of usable events, by time
  std::vector<std::vector<ArmState>> armStates_;
  std::vector<std::vector<ObjectState>> objectStates_;
  std::vector<double> gripReference_;  // per arm: object angle minus wrist angle at hold start
  std::vector<Violation> violations_;
  std::unordered_map<std::string, std::pair<std::size_t, long>> open_;  // key -> (index, step)
  std::size_t framesChecked_ = 0;
  std::size_t statesChecked_ = 0;
};

}  // namespace

const char* toString(ViolationKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  return index < kViolationKindCount ? kKindNames[index] : "unknown";
}

std::string formatViolation(const Violation& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "t=" << v.t << "  " << toString(v.kind);
  if (!v.bodies.empty()) out << "  " << join(v.bodies, " / ");
  out << ": " << v.message;
  if (v.tEnd > v.t) out << " (until t=" << v.tEnd << ")";
  return out.str();
}

std::vector<ViolationKind> ValidationReport::kinds() const {
  std::vector<ViolationKind> out;
  for (std::size_t i = 0; i < kViolationKindCount; ++i)
    if (perKind[i] > 0) out.push_back(static_cast<ViolationKind>(i));
  return out;
}

std::string ValidationReport::summary() const {
  if (total == 0) return "no violations";
  std::string out = std::to_string(total) + (total == 1 ? " violation: " : " violations: ");
  bool first = true;
  for (std::size_t i = 0; i < kViolationKindCount; ++i) {
    if (perKind[i] == 0) continue;
    if (!first) out += ", ";
    first = false;
    out += std::to_string(perKind[i]) + " " + kKindNames[i];
  }
  return out;
}

ValidationReport validatePlan(const Scene& scene, const Plan& plan,
                              const ValidationOptions& options) {
  return Validator(scene, plan, options).run();
}

}  // namespace mamp::sequencing
