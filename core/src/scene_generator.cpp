#include "mamp/core/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "mamp/core/grasping.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_geometry.h"

namespace mamp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFold = 0.15;        // rad: how far from straight back a resting forearm lies
constexpr double kWall = 0.5;         // thickness of a pocket's wall
constexpr double kRailLength = 1.0;   // feeder rails stick out this far from the left wall
constexpr double kRailWidth = 0.3;    // and are this thick
constexpr double kSlotGap = 0.35;     // between an object in a feeder and the rails around it
constexpr int kPlacementTries = 300;  // random poses tried per goal or rock

/// Numbers as they will be written: coordinates to 1e-3, so that the scene checked here is the
/// scene the file holds.
/// (Dividing by the whole number `perUnit` gives the double nearest the decimal, which is written
/// back in its short form: 9.7, not 9.700000000000001.)
double rounded(double value, double perUnit = 1000.0) {
  const double r = std::round(value * perUnit) / perUnit;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

Pose2 roundedPose(const Pose2& p) {
  return {rounded(p.x), rounded(p.y), rounded(p.theta, 1e4)};
}

Polygon rectangle(double halfWidth, double halfHeight) {
  return {{{-halfWidth, -halfHeight},
           {halfWidth, -halfHeight},
           {halfWidth, halfHeight},
           {-halfWidth, halfHeight}}};
}

Polygon box(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

/// One layout attempt; the random numbers come from the generator's one stream.
class Layout {
 public:
  Layout(const SceneGeneratorOptions& options, std::mt19937_64& rng)
      : options_(options), rng_(rng) {}

  std::optional<Scene> build(std::string& failure) {
    makeWorkspace();
    makeArms();
    makeObjectShapes();
    makeFeeders();
    makePockets();
    makeRocks();
    // Shapes are final: the placement tests need them, the poses come next.
    geometry_ = std::make_unique<SceneGeometry>(scene_, defaultClearance(scene_.workspace));
    step_ = defaultCollisionStep(scene_.workspace);
    rest_ = geometry_->restConfigs();
    if (!placeInitials(failure) || !placeGoals(failure)) return std::nullopt;
    const SceneGeometry final(scene_, defaultClearance(scene_.workspace));
    const CheckReport report = runPreliminaryChecks(final, step_);
    if (!report.passed()) {
      const CheckResult f = report.failures().front();
      failure = f.subject + ": " + f.check + " -- " + f.detail;
      return std::nullopt;
    }
    return scene_;
  }

 private:
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) * 0x1.0p-53);
  }
  int below(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  double width() const { return scene_.workspace.width(); }
  double height() const { return scene_.workspace.height(); }

  void makeWorkspace() {
    // Koga's 20 x 14 for up to 8 objects, growing with the square root of the count beyond.
    const double scale = std::max(1.0, std::sqrt(options_.objects / 8.0));
    scene_.workspace.min = Vec2(0, 0);
    scene_.workspace.max = Vec2(rounded(20 * scale, 1.0), rounded(14 * scale, 1.0));
    scene_.name = "generated_" + std::to_string(options_.seed);
  }

  void makeArms() {
    const double w = width(), h = height();
    const std::array<Vec2, 4> bases = {Vec2(1, 1), Vec2(w - 1, h - 1), Vec2(w - 1, 1),
                                       Vec2(1, h - 1)};
    // Each rests along its own wall, folded back inside: bottom, top, right, left.
    const std::array<double, 4> along = {0.0, kPi, kPi / 2, -kPi / 2};
    const double diagonal = std::hypot(w - 2, h - 2);
    double reach = 0.0;
    if (options_.reachesOverlap)
      reach = (options_.arms == 1 ? 0.85 : 0.72) * diagonal;
    else  // apart: short of half the way to the nearest other base
      reach = 0.46 * (options_.arms <= 2 ? diagonal : h - 2);
    for (int a = 0; a < options_.arms; ++a) {
      Arm arm;
      arm.name = "ARM_" + std::to_string(a + 1);
      arm.base = bases[a];
      const double link = rounded(0.5 * reach * uniform(0.95, 1.0), 100.0);
      arm.link1 = link;
      arm.link2 = link;
      arm.linkWidth = 0.3;
      arm.rest = {rounded(wrapAngle(along[a]), 1e4), rounded(kPi - kFold, 1e4), 0.0};
      scene_.arms.push_back(arm);
    }
  }

  void makeObjectShapes() {
    const int n = options_.objects;
    // By default a quarter take two arms, where two arms can hold one object together: with
    // overlapping reaches.
    int twoArm = options_.twoArmObjects >= 0
                     ? options_.twoArmObjects
                     : (options_.arms >= 2 && options_.reachesOverlap ? n / 4 : 0);
    twoArm = std::min(twoArm, n);
    // Which objects take two arms: a seeded choice, not always the last ones.
    std::vector<char> needsTwo(n, 0);
    for (int i = 0; i < twoArm; ++i) needsTwo[i] = 1;
    for (int i = n - 1; i > 0; --i) std::swap(needsTwo[i], needsTwo[below(i + 1)]);
    for (int i = 0; i < n; ++i) {
      MovableObject object;
      object.name = "OBJ_" + std::to_string(i + 1);
      if (needsTwo[i]) {
        const double length = rounded(uniform(3.0, 4.4), 10.0);
        const double thickness = rounded(uniform(0.6, 0.9), 10.0);
        object.polygon = rectangle(length / 2, thickness / 2);
        object.armsRequired = 2;
        const double g = rounded(length / 2 - 0.35, 100.0);
        object.grasps = {{-g, 0.0}, {g, 0.0}};
      } else {
        const double sx = rounded(uniform(0.9, 1.4), 10.0);
        const double sy = rounded(uniform(0.9, 1.4), 10.0);
        object.polygon = rectangle(sx / 2, sy / 2);
        object.armsRequired = 1;
        if (options_.graspPoints >= 2) {
          const double g = rounded(sx / 2 - 0.25, 100.0);
          object.grasps = {{-g, 0.0}, {g, 0.0}};
        } else {
          object.grasps = {{0.0, 0.0}};
        }
      }
      scene_.objects.push_back(object);
    }
  }

  static Aabb2 extent(const MovableObject& object) { return boundingBox(object.polygon); }

  /// Slots along the left wall, top down, in columns; rails between the slots of the first.
  void makeFeeders() {
    if (!options_.feeders) return;
    const double top = height() - 0.5;
    double x = 0.4;  // left edge of the column
    double cursor = top;
    double columnWidth = 0.0;
    bool firstColumn = true;
    int rails = 0;
    for (int i = 0; i < static_cast<int>(scene_.objects.size()); ++i) {
      const Aabb2 e = extent(scene_.objects[i]);
      if (cursor - e.height() - 2 * kSlotGap < 0.5) {  // next column
        x += columnWidth + 1.2;
        cursor = top;
        columnWidth = 0.0;
        firstColumn = false;
      }
      const double yc = cursor - kSlotGap - e.height() / 2;
      slots_.push_back({rounded(x + e.width() / 2), rounded(yc), 0.0});
      columnWidth = std::max(columnWidth, e.width());
      cursor = yc - e.height() / 2 - kSlotGap;
      if (firstColumn && cursor - kRailWidth - 1.5 > 0.5) {
        scene_.obstacles.push_back(
            {"feeder_rail_" + std::to_string(++rails),
             box(0, rounded(cursor - kRailWidth), kRailLength, rounded(cursor))});
        cursor -= kRailWidth;
      }
    }
    feederRight_ = x + columnWidth + 0.5;
  }

  /// Dead-end corridors along the top and the bottom walls, closed by the right wall.
  void makePockets() {
    int oneArm = 0;
    double size = 0.0;
    for (const auto& o : scene_.objects)
      if (o.armsRequired == 1) {
        ++oneArm;
        const Aabb2 e = extent(o);
        size = std::max({size, e.width(), e.height()});
      }
    if (options_.pockets == 0 || oneArm == 0) return;
    const int perPocket = std::max(2, (oneArm + options_.pockets - 1) / options_.pockets * 2 / 3);
    const double inner = rounded(size + 1.4, 10.0);  // the corridor's free height
    const double pitch = size + 0.45;
    for (int p = 0; p < options_.pockets; ++p) {
      const int goals = std::min(perPocket, oneArm - p * perPocket);
      if (goals <= 0) break;
      const double length =
          rounded(std::min(0.6 * width(), goals * pitch + 0.6 + uniform(0.0, 1.5)), 10.0);
      const double x0 = rounded(width() - length);
      Pocket pocket;
      if (p == 0) {  // along the top wall
        const double y = rounded(height() - inner);
        scene_.obstacles.push_back({"pocket_1_wall", box(x0, rounded(y - kWall), width(), y)});
        pocket.area = box(x0, y, width(), height());
        pocket.centerY = height() - inner / 2;
      } else {  // along the bottom wall
        scene_.obstacles.push_back(
            {"pocket_2_wall", box(x0, inner, width(), rounded(inner + kWall))});
        pocket.area = box(x0, 0, width(), inner);
        pocket.centerY = inner / 2;
      }
      // Goal slots from the dead end out to the mouth.
      for (int g = 0; g < goals; ++g)
        pocket.slots.push_back(
            {rounded(width() - 0.4 - size / 2 - g * pitch), rounded(pocket.centerY), 0.0});
      keepClear_.push_back(boundingBox(pocket.area).inflated(1.0));
      pockets_.push_back(pocket);
    }
  }

  void makeRocks() {
    std::vector<Aabb2> placed = keepClear_;
    for (const auto& o : scene_.obstacles) placed.push_back(boundingBox(o.polygon));
    for (const auto& arm : scene_.arms) placed.push_back(Aabb2{arm.base, arm.base}.inflated(1.5));
    int made = 0;
    for (int tries = 0; made < options_.obstacles && tries < kPlacementTries * 4; ++tries) {
      const double hw = rounded(uniform(0.3, 1.1), 10.0), hh = rounded(uniform(0.3, 1.1), 10.0);
      const Pose2 pose = roundedPose({uniform(feederRight_ + 1.5, width() - 1.5),
                                      uniform(1.5, height() - 1.5), uniform(-kPi, kPi)});
      Polygon rock = transformed(rectangle(hw, hh), pose);
      for (auto& v : rock.vertices) v = Vec2(rounded(v.x()), rounded(v.y()));
      const Aabb2 bounds = boundingBox(rock);
      if (!scene_.workspace.inflated(-0.5).contains(bounds)) continue;
      // Room to pass between rocks, walls and feeders: more than an object's width.
      const Aabb2 room = bounds.inflated(1.2);
      if (std::any_of(placed.begin(), placed.end(),
                      [&](const Aabb2& b) { return b.overlaps(room); }))
        continue;
      placed.push_back(bounds);
      scene_.obstacles.push_back({"rock_" + std::to_string(++made), rock});
    }
  }

  bool graspable(int object, const Pose2& pose) const {
    return isGraspable(*geometry_, object, pose, rest_, step_);
  }

  bool freeAt(int object, const Pose2& pose, const std::vector<ObjectPlacement>& others) const {
    return geometry_->objectPlacementFree(object, pose, others);
  }

  bool insideKeepClear(int object, const Pose2& pose) const {
    const Aabb2 b = boundingBox(transformed(scene_.objects[object].polygon, pose));
    return std::any_of(keepClear_.begin(), keepClear_.end(),
                       [&](const Aabb2& k) { return k.overlaps(b); });
  }

  /// A random pose of the object, clear of `others`, graspable, away from the pockets.
  std::optional<Pose2> randomPose(int object, const std::vector<ObjectPlacement>& others) {
    for (int t = 0; t < kPlacementTries; ++t) {
      const Pose2 pose = roundedPose(
          {uniform(1.0, width() - 1.0), uniform(1.0, height() - 1.0), uniform(-kPi, kPi)});
      if (insideKeepClear(object, pose) || !freeAt(object, pose, others)) continue;
      if (graspable(object, pose)) return pose;
    }
    return std::nullopt;
  }

  std::string placementFailure(int object, const std::string& what) const {
    const bool two = scene_.objects[object].armsRequired == 2;
    return "no " + what + " found in " + std::to_string(kPlacementTries) +
           " random tries that is collision-free and " +
           (two ? "where two arms reach two of its grasp points (two-arm object)"
                : "where an arm reaches a grasp point") +
           (two && !options_.reachesOverlap ? "; the arms' reaches are apart" : "");
  }

  bool placeInitials(std::string& failure) {
    std::vector<ObjectPlacement> placed;
    std::vector<char> slotUsed(slots_.size(), 0);
    // Two-arm objects first: fewer feeder slots suit them.
    std::vector<int> order;
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i < static_cast<int>(scene_.objects.size()); ++i)
        if ((scene_.objects[i].armsRequired == 2) == (pass == 0)) order.push_back(i);
    for (int i : order) {
      std::optional<Pose2> pose;
      for (std::size_t s = 0; s < slots_.size() && !pose; ++s) {
        if (slotUsed[s]) continue;
        // A slot is cut for the object listed there; another fits if it is no larger.
        Pose2 candidate = slots_[s];
        candidate.x = rounded(candidate.x - extent(scene_.objects[s]).width() / 2 +
                              extent(scene_.objects[i]).width() / 2);
        if (freeAt(i, candidate, placed) && graspable(i, candidate)) {
          pose = candidate;
          slotUsed[s] = 1;
        }
      }
      if (!pose) pose = randomPose(i, placed);
      if (!pose) {
        failure = scene_.objects[i].name + ": " + placementFailure(i, "initial pose");
        return false;
      }
      scene_.objects[i].initial = *pose;
      placed.push_back({i, *pose});
    }
    return true;
  }

  bool placeGoals(std::string& failure) {
    std::vector<ObjectPlacement> placed;
    std::vector<int> oneArm, twoArm;
    for (int i = 0; i < static_cast<int>(scene_.objects.size()); ++i)
      (scene_.objects[i].armsRequired == 1 ? oneArm : twoArm).push_back(i);
    // Pocket goals go to seeded one-arm objects, deepest slot first.
    for (int i = static_cast<int>(oneArm.size()) - 1; i > 0; --i)
      std::swap(oneArm[i], oneArm[below(i + 1)]);
    std::size_t next = 0;
    for (const auto& pocket : pockets_)
      for (const Pose2& slot : pocket.slots) {
        if (next == oneArm.size()) break;
        const int i = oneArm[next];
        if (!freeAt(i, slot, placed) || !graspable(i, slot)) continue;
        scene_.objects[i].goal = slot;
        placed.push_back({i, slot});
        ++next;
      }
    std::vector<int> rest(twoArm);
    rest.insert(rest.end(), oneArm.begin() + static_cast<std::ptrdiff_t>(next), oneArm.end());
    for (int i : rest) {
      const auto pose = randomPose(i, placed);
      if (!pose) {
        failure = scene_.objects[i].name + ": " + placementFailure(i, "goal");
        return false;
      }
      scene_.objects[i].goal = *pose;
      placed.push_back({i, *pose});
    }
    return true;
  }

  struct Pocket {
    Polygon area;
    double centerY = 0.0;
    std::vector<Pose2> slots;
  };

  const SceneGeneratorOptions& options_;
  std::mt19937_64& rng_;
  Scene scene_;
  std::unique_ptr<SceneGeometry> geometry_;
  double step_ = 0.0;
  std::vector<ArmConfig> rest_;
  std::vector<Pose2> slots_;  // feeder slots, top down, cut for the object of the same index
  double feederRight_ = 0.0;  // right edge of the feeders
  std::vector<Pocket> pockets_;
  std::vector<Aabb2> keepClear_;  // pockets and their mouths: no rocks, no other goals
};

}  // namespace

std::string checkGeneratorOptions(const SceneGeneratorOptions& o) {
  if (o.objects < 1 || o.objects > 40) return "objects must be 1 to 40";
  if (o.arms < 1 || o.arms > 4) return "arms must be 1 to 4";
  if (o.twoArmObjects > o.objects) return "two-arm objects cannot outnumber the objects";
  if (o.twoArmObjects > 0 && o.arms < 2) return "two-arm objects need at least 2 arms";
  if (o.obstacles < 0 || o.obstacles > 40) return "obstacles must be 0 to 40";
  if (o.pockets < 0 || o.pockets > 2) return "pockets must be 0 to 2";
  if (o.graspPoints < 1 || o.graspPoints > 2) return "grasp points must be 1 or 2";
  if (o.attempts < 1 || o.attempts > 100000) return "attempts must be 1 to 100000";
  return "";
}

GeneratedScene generateScene(const SceneGeneratorOptions& options) {
  GeneratedScene out;
  std::mt19937_64 rng(options.seed);
  for (out.attempts = 1; out.attempts <= options.attempts; ++out.attempts) {
    Layout layout(options, rng);
    out.scene = layout.build(out.failure);
    if (out.scene) {
      out.failure.clear();
      return out;
    }
  }
  out.attempts = options.attempts;
  return out;
}

std::string describeGeneratorOptions(const SceneGeneratorOptions& o) {
  std::ostringstream out;
  out << "mamp generate --seed " << o.seed << " --objects " << o.objects;
  if (o.twoArmObjects >= 0) out << " --two-arm " << o.twoArmObjects;
  out << " --arms " << o.arms << " --reach " << (o.reachesOverlap ? "overlap" : "apart")
      << " --obstacles " << o.obstacles << " --pockets " << o.pockets << " --grasp-points "
      << o.graspPoints;
  if (!o.feeders) out << " --no-feeders";
  return out.str();
}

}  // namespace mamp
