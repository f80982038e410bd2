#include "mamp/core/preliminary_checks.h"

#include <algorithm>
#include <sstream>

#include "mamp/core/grasping.h"

namespace mamp {

bool CheckReport::passed() const {
  return std::all_of(results.begin(), results.end(), [](const CheckResult& r) { return r.passed; });
}

std::vector<CheckResult> CheckReport::failures() const {
  std::vector<CheckResult> out;
  std::copy_if(results.begin(), results.end(), std::back_inserter(out),
               [](const CheckResult& r) { return !r.passed; });
  return out;
}

namespace {

enum class Placement { Initial, Goal };

class Checker {
 public:
  Checker(const SceneGeometry& geometry, CheckReport& report, double reachMargin)
      : geometry_(geometry), scene_(geometry.scene()), report_(report), reachMargin_(reachMargin) {}

  void checkRest() {
    const auto rest = geometry_.restConfigs();
    for (std::size_t a = 0; a < rest.size(); ++a) {
      const int hit = geometry_.firstArmHit(static_cast<int>(a), rest[a], rest);
      if (hit > static_cast<int>(a)) {
        add("arms", "rest configurations collision-free", false,
            scene_.arms[a].name + " at rest collides with " + scene_.arms[hit].name + " at rest");
        return;
      }
    }
    add("arms", "rest configurations collision-free", true, "");
  }

  void checkObject(int object, Placement which) {
    const MovableObject& obj = scene_.objects[object];
    const std::string label = which == Placement::Goal ? "goal" : "initial";
    if (which == Placement::Goal && !obj.goal) {
      add(obj.name, "goal defined", false,
          "no goal pose given (in the scene file or on the command line)");
      return;
    }
    const Pose2 pose = which == Placement::Goal ? *obj.goal : obj.initial;

    const bool inside = geometry_.insideWorkspace(object, pose);
    add(obj.name, label + " inside workspace", inside,
        inside ? "" : "part of the object lies outside the workspace at " + formatPose(pose));

    std::string collision;
    if (const int hit = geometry_.firstObstacleHit(object, pose); hit >= 0)
      collision = "overlaps obstacle '" + scene_.obstacles[hit].name + "'";
    const auto others = placements(object, which);
    if (const int hit = geometry_.firstPlacementHit(object, pose, others);
        collision.empty() && hit >= 0)
      collision =
          "overlaps object '" + scene_.objects[others[hit].object].name + "' at its " + label;
    add(obj.name, label + " collision-free", collision.empty(), collision);

    if (scene_.arms.empty()) return;  // pure object-path problem: nothing grasps
    const std::string why = graspFailure(object, pose);
    add(obj.name, label + " graspable", why.empty(), why);
  }

 private:
  std::vector<ObjectPlacement> placements(int except, Placement which) const {
    std::vector<ObjectPlacement> out;
    for (int i = 0; i < static_cast<int>(scene_.objects.size()); ++i) {
      if (i == except) continue;
      const auto& o = scene_.objects[i];
      if (which == Placement::Goal && !o.goal) continue;
      out.push_back({i, which == Placement::Goal ? *o.goal : o.initial});
    }
    return out;
  }

  /// Empty when the object is graspable at `pose` with the other arms at rest; otherwise says
  /// whether reach or arm-arm collision is the obstacle.
  std::string graspFailure(int object, const Pose2& pose) const {
    const MovableObject& obj = scene_.objects[object];
    if (isGraspable(geometry_, object, pose, geometry_.restConfigs(), reachMargin_)) return "";
    const int arms = static_cast<int>(scene_.arms.size());
    const int points = static_cast<int>(obj.grasps.size());
    std::vector<std::vector<bool>> reaches(arms, std::vector<bool>(points, false));
    std::vector<std::string> reaching;  // names of the arms that reach some grasp point
    for (int a = 0; a < arms; ++a) {
      for (int g = 0; g < points; ++g)
        reaches[a][g] =
            reachesWithMargin(scene_.arms[a], transformPoint(pose, obj.grasps[g]), reachMargin_);
      if (std::find(reaches[a].begin(), reaches[a].end(), true) != reaches[a].end())
        reaching.push_back(scene_.arms[a].name);
    }
    const std::string who = joined(reaching);
    if (obj.armsRequired == 1) {
      if (reaching.empty()) return "no arm reaches any of its grasp points" + marginNote();
      // Name the collisions: each reaching arm, holding, against the arms at rest.
      std::vector<std::string> hits;
      const auto rest = geometry_.restConfigs();
      for (const Grasp& grasp : candidateGrasps(scene_, object)) {
        const ArmHold& hold = grasp.holds.front();
        const auto q = holdConfiguration(scene_, object, pose, hold);
        if (!q) continue;
        const int hit = geometry_.firstArmHit(hold.arm, *q, rest);
        if (hit < 0) continue;
        const std::string text = scene_.arms[hold.arm].name + " with " + scene_.arms[hit].name;
        if (std::find(hits.begin(), hits.end(), text) == hits.end()) hits.push_back(text);
      }
      return "every arm that reaches a grasp point collides with another arm (" + joined(hits) +
             ")";
    }
    bool pair = false;  // two distinct arms reaching two distinct grasp points
    for (int a1 = 0; a1 < arms && !pair; ++a1)
      for (int a2 = 0; a2 < arms && !pair; ++a2)
        for (int g1 = 0; g1 < points && !pair; ++g1)
          for (int g2 = 0; g2 < points && !pair; ++g2)
            pair = a1 != a2 && g1 != g2 && reaches[a1][g1] && reaches[a2][g2];
    const std::string noPair = "no two distinct arms reach two distinct grasp points";
    if (pair) return noPair + " without colliding";
    if (reaching.empty()) return noPair + ": no arm reaches any" + marginNote();
    if (reaching.size() == 1) return noPair + ": only " + who + " reaches any" + marginNote();
    return noPair + ": " + who + " reach only the same one" + marginNote();
  }

  // Arm planning keeps grasp points a collision step inside the reach; say so, since a point
  // just inside the bare reach then fails too.
  std::string marginNote() const {
    if (reachMargin_ <= 0.0) return "";
    std::ostringstream out;
    out << " (at least " << reachMargin_ << " inside the reach, the collision step)";
    return out.str();
  }

  static std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
      out += names[i];
    }
    return out;
  }

  static std::string formatPose(const Pose2& p) {
    return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.theta) +
           "]";
  }

  void add(const std::string& subject, const std::string& check, bool passed,
           const std::string& detail) {
    report_.results.push_back({subject, check, passed, passed ? std::string() : detail});
  }

  const SceneGeometry& geometry_;
  const Scene& scene_;
  CheckReport& report_;
  double reachMargin_;
};

}  // namespace

CheckReport runPreliminaryChecks(const SceneGeometry& geometry, double reachMargin) {
  CheckReport report;
  Checker checker(geometry, report, reachMargin);
  if (!geometry.scene().arms.empty()) checker.checkRest();
  for (int i = 0; i < static_cast<int>(geometry.scene().objects.size()); ++i) {
    checker.checkObject(i, Placement::Initial);
    checker.checkObject(i, Placement::Goal);
  }
  return report;
}

}  // namespace mamp
