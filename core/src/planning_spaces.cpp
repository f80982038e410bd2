#include "mamp/core/planning_spaces.h"

#include <algorithm>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/swept_motion_validator.h"

namespace mamp {

namespace ob = ompl::base;

namespace {
// OMPL refuses fractions outside (0, 1); the configuration keeps real steps far inside.
double resolutionFraction(double fraction) {
  return std::clamp(fraction, 1e-9, 0.5);
}
}  // namespace

double defaultCollisionStep(const Aabb2& workspace) {
  return 0.01 * std::min(workspace.width(), workspace.height());
}

double resolvedCollisionStep(const SpaceSettings& settings, const Aabb2& workspace) {
  return settings.collisionStep > 0.0 ? settings.collisionStep : defaultCollisionStep(workspace);
}

ob::SpaceInformationPtr makeObjectSpaceInformation(SceneGeometryPtr geometry, int object,
                                                   std::vector<ObjectPlacement> world,
                                                   const SpaceSettings& settings,
                                                   std::vector<PosePredicate> predicates) {
  const Scene& scene = geometry->scene();
  auto space = makeObjectStateSpace(scene.workspace);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto checker =
      std::make_shared<ObjectValidityChecker>(si.get(), geometry, object, std::move(world));
  for (auto& predicate : predicates) checker->addPredicate(std::move(predicate));
  si->setStateValidityChecker(checker);

  const double step = resolvedCollisionStep(settings, scene.workspace);
  const double radius = geometry->objectShape(object).boundingRadius();
  si->setMotionValidator(std::make_shared<SweptMotionValidator>(
      si.get(), step, [radius](const ob::State* a, const ob::State* b) {
        const Pose2 pa = poseOf(a), pb = poseOf(b);
        return (pb.position() - pa.position()).norm() +
               radius * std::abs(angleDifference(pa.theta, pb.theta));
      }));
  // OMPL's own interpolation helpers use this fraction; keep it at the same physical step.
  si->setStateValidityCheckingResolution(resolutionFraction(step / space->getMaximumExtent()));
  si->setup();
  return si;
}

ob::SpaceInformationPtr makeArmSpaceInformation(SceneGeometryPtr geometry, int arm,
                                                std::vector<ArmConfig> arms,
                                                const SpaceSettings& settings) {
  const Scene& scene = geometry->scene();
  const Arm& model = scene.arms[arm];
  auto space = std::make_shared<ArmStateSpace>(model);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      std::make_shared<ArmValidityChecker>(si.get(), geometry, arm, std::move(arms)));

  const double step = resolvedCollisionStep(settings, scene.workspace);
  si->setMotionValidator(std::make_shared<SweptMotionValidator>(
      si.get(), step, [model](const ob::State* a, const ob::State* b) {
        return maxLinkDisplacement(model, armConfigOf(a), armConfigOf(b));
      }));
  const double radiansPerStep = step / (model.link1 + 2.0 * model.link2);
  si->setStateValidityCheckingResolution(
      resolutionFraction(radiansPerStep / space->getMaximumExtent()));
  si->setup();
  return si;
}

}  // namespace mamp
