#include "mamp/core/grasping.h"

#include <algorithm>

namespace mamp {

bool Grasp::usesArm(int arm) const {
  return std::any_of(holds.begin(), holds.end(), [arm](const ArmHold& h) { return h.arm == arm; });
}

std::string describe(const Scene& scene, const Grasp& grasp) {
  std::string text;
  for (const auto& hold : grasp.holds) {
    if (!text.empty()) text += " + ";
    text += scene.arms[hold.arm].name + "@g" + std::to_string(hold.graspPoint) + "/" +
            toString(hold.branch);
  }
  return text;
}

std::vector<Grasp> candidateGrasps(const Scene& scene, int object) {
  const MovableObject& obj = scene.objects[object];
  const int arms = static_cast<int>(scene.arms.size());
  const int points = static_cast<int>(obj.grasps.size());
  const ElbowBranch branches[] = {ElbowBranch::Positive, ElbowBranch::Negative};
  std::vector<Grasp> grasps;
  if (obj.armsRequired == 1) {
    for (int a = 0; a < arms; ++a)
      for (int g = 0; g < points; ++g)
        for (ElbowBranch b : branches) grasps.push_back({{{a, g, b}}});
    return grasps;
  }
  for (int a1 = 0; a1 < arms; ++a1)
    for (int a2 = a1 + 1; a2 < arms; ++a2)
      for (int g1 = 0; g1 < points; ++g1)
        for (int g2 = 0; g2 < points; ++g2) {
          if (g1 == g2) continue;
          for (ElbowBranch b1 : branches)
            for (ElbowBranch b2 : branches) grasps.push_back({{{a1, g1, b1}, {a2, g2, b2}}});
        }
  return grasps;
}

std::optional<ArmConfig> holdConfiguration(const Scene& scene, int object, const Pose2& pose,
                                           const ArmHold& hold) {
  const Vec2 point = transformPoint(pose, scene.objects[object].grasps[hold.graspPoint]);
  return inverseKinematics(scene.arms[hold.arm], point, pose.theta, hold.branch);
}

Pose2 heldObjectPose(const Arm& arm, const ArmConfig& q, const Vec2& graspPoint) {
  const ArmPose fk = forwardKinematics(arm, q);
  const Vec2 origin = fk.wrist - rotate(graspPoint, fk.wristAngle);
  return {origin.x(), origin.y(), fk.wristAngle};
}

std::optional<std::vector<ArmConfig>> graspConfiguration(const SceneGeometry& geometry, int object,
                                                         const Pose2& pose, const Grasp& grasp,
                                                         const std::vector<ArmConfig>& arms,
                                                         double reachMargin) {
  const Scene& scene = geometry.scene();
  std::vector<ArmConfig> configs;
  std::vector<ArmConfig> placed = arms;
  for (const auto& hold : grasp.holds) {
    if (reachMargin > 0.0 &&
        !reachesWithMargin(scene.arms[hold.arm],
                           transformPoint(pose, scene.objects[object].grasps[hold.graspPoint]),
                           reachMargin))
      return std::nullopt;
    auto q = holdConfiguration(scene, object, pose, hold);
    if (!q) return std::nullopt;
    configs.push_back(*q);
    placed[hold.arm] = *q;
  }
  // Each holding arm against every other arm: the other holders at their grasp, the rest as given.
  for (std::size_t i = 0; i < grasp.holds.size(); ++i) {
    const int arm = grasp.holds[i].arm;
    if (geometry.firstArmHit(arm, configs[i], placed) >= 0) return std::nullopt;
  }
  return configs;
}

bool isGraspable(const SceneGeometry& geometry, int object, const Pose2& pose,
                 const std::vector<ArmConfig>& arms, double reachMargin) {
  for (const Grasp& grasp : candidateGrasps(geometry.scene(), object))
    if (graspConfiguration(geometry, object, pose, grasp, arms, reachMargin)) return true;
  return false;
}

}  // namespace mamp
