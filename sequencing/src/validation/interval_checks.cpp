#include "validation/interval_checks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "mamp/core/arm_kinematics.h"
#include "validation/state_geometry.h"

namespace mamp::sequencing::validation {

void checkFrameDensity(ValidationContext& c, int k) {
  if (!c.densityUsable) return;
  const CheckPoint where = CheckPoint::betweenFrames(k);
  const double t = c.plan.frames[k].t;
  const double limit = c.plan.maxStep + c.options.stepSlack;
  // The joints bound every link point, the vertices every object point.
  for (std::size_t a = 0; a < c.scene.arms.size(); ++a) {
    const ArmState& s0 = c.armStates[k][a];
    const ArmState& s1 = c.armStates[k + 1][a];
    const double d = std::max((s1.elbow - s0.elbow).norm(), (s1.wrist - s0.wrist).norm());
    if (d > limit)
      c.log.add(ViolationKind::FrameDensity, t, where, {c.armName(static_cast<int>(a))}, [&] {
        return "its links move up to " + num(d) + " " + where.text() + " (max_step " +
               num(c.plan.maxStep) + ")";
      });
  }
  for (std::size_t o = 0; o < c.scene.objects.size(); ++o) {
    const auto& v0 = c.objectStates[k][o].world.vertices;
    const auto& v1 = c.objectStates[k + 1][o].world.vertices;
    double d = 0.0;
    for (std::size_t i = 0; i < v0.size(); ++i) d = std::max(d, (v1[i] - v0[i]).norm());
    if (d > limit)
      c.log.add(ViolationKind::FrameDensity, t, where, {c.objectName(static_cast<int>(o))}, [&] {
        return "it moves up to " + num(d) + " " + where.text() + " (max_step " +
               num(c.plan.maxStep) + ")";
      });
  }
}

// Arms move by joint interpolation between frames, so the chord is the speed. The allowance
// covers rounding: relative speedSlack, plus a few ulps of the frame times (frames may be 1e-9 s
// apart).
void checkJointSpeed(ValidationContext& c, int k) {
  if (!(c.plan.maxJointSpeed > 0.0)) return;  // not given
  const PlanFrame& f0 = c.plan.frames[k];
  const PlanFrame& f1 = c.plan.frames[k + 1];
  const double dt = f1.t - f0.t;
  if (!(dt > 0.0)) return;  // reported as frame timing
  const double v = c.plan.maxJointSpeed;
  const double eps = std::numeric_limits<double>::epsilon();
  const double timeRounding = 16.0 * eps * std::max({1.0, std::abs(f0.t), std::abs(f1.t)});
  const double limit = v * (dt + timeRounding) * (1.0 + c.options.speedSlack) + 16.0 * eps;
  for (std::size_t a = 0; a < c.scene.arms.size(); ++a) {
    for (int j = 0; j < 3; ++j) {
      const double turn = std::abs(angleDifference(f0.arms[a][j], f1.arms[a][j]));
      if (turn <= limit) continue;
      c.log.add(ViolationKind::JointSpeed, f0.t, CheckPoint::betweenFrames(k),
                {c.armName(static_cast<int>(a))}, [&] {
                  std::ostringstream speed;
                  speed << std::setprecision(10) << turn / dt;
                  return "joint " + std::to_string(j + 1) + " turns at " + speed.str() +
                         " rad/s between frames " + std::to_string(k) + " and " +
                         std::to_string(k + 1) + " (max_joint_speed " + num(v) + ")";
                });
      break;  // one report per arm and interval
    }
  }
}

void checkStatesBetween(ValidationContext& c, int k) {
  if (!c.densityUsable) return;
  const Scene& scene = c.scene;
  const PlanFrame& f0 = c.plan.frames[k];
  const PlanFrame& f1 = c.plan.frames[k + 1];
  auto& scratch = c.intervalScratch;
  std::vector<char>& movingArms = scratch.movingArms;
  std::vector<char>& movingObjects = scratch.movingObjects;
  movingArms.assign(scene.arms.size(), 0);
  movingObjects.assign(scene.objects.size(), 0);
  double travel = 0.0;  // bound on how far any point travels along the interpolation
  bool any = false;
  for (std::size_t a = 0; a < scene.arms.size(); ++a) {
    if (f0.arms[a] == f1.arms[a]) continue;
    movingArms[a] = 1;
    any = true;
    travel = std::max(travel, maxLinkDisplacement(scene.arms[a], f0.arms[a], f1.arms[a]));
  }
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const Pose2& p0 = f0.objects[o];
    const Pose2& p1 = f1.objects[o];
    if (p0.x == p1.x && p0.y == p1.y && p0.theta == p1.theta) continue;
    movingObjects[o] = 1;
    any = true;
    travel = std::max(travel, (p1.position() - p0.position()).norm() +
                                  c.objectRadii[o] * std::abs(angleDifference(p0.theta, p1.theta)));
  }
  if (!any) return;
  const double resolution = c.options.substepFraction * c.sampleStep;
  const double wanted = std::ceil(travel / resolution);
  const int n =
      static_cast<int>(std::clamp(wanted, 1.0, static_cast<double>(c.options.maxSubsteps)));
  if (n <= 1) return;

  std::vector<ObjectState>& objectScratch = scratch.objects;
  std::vector<ArmState>& armScratch = scratch.arms;
  objectScratch.resize(scene.objects.size());
  armScratch.resize(scene.arms.size());
  StateView& view = scratch.view;
  view.objects.resize(scene.objects.size());
  view.arms.resize(scene.arms.size());
  view.movingObjects = &movingObjects;
  view.movingArms = &movingArms;
  for (std::size_t o = 0; o < view.objects.size(); ++o)
    view.objects[o] = movingObjects[o] ? &objectScratch[o] : &c.objectStates[k][o];
  for (std::size_t a = 0; a < view.arms.size(); ++a)
    view.arms[a] = movingArms[a] ? &armScratch[a] : &c.armStates[k][a];
  const CheckPoint where = CheckPoint::betweenFrames(k);
  for (int i = 1; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    for (std::size_t o = 0; o < view.objects.size(); ++o)
      if (movingObjects[o])
        setObjectState(objectScratch[o], scene.objects[o],
                       interpolate(f0.objects[o], f1.objects[o], s));
    for (std::size_t a = 0; a < view.arms.size(); ++a)
      if (movingArms[a])
        armScratch[a] = makeArmState(scene.arms[a], interpolate(f0.arms[a], f1.arms[a], s));
    ++c.statesChecked;
    checkStateGeometry(c, f0.t + s * (f1.t - f0.t), where, view);
  }
}

}  // namespace mamp::sequencing::validation
