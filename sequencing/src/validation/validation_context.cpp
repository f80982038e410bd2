#include "validation/validation_context.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace mamp::sequencing::validation {

namespace {

constexpr double kDefaultStepFraction = 0.01;  // of the workspace's shorter side

}  // namespace

std::string num(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

ValidationContext::ValidationContext(const Scene& scene_, const Plan& plan_,
                                     const ValidationOptions& options_)
    : scene(scene_), plan(plan_), options(options_) {
  const double size = std::max(scene.workspace.width(), scene.workspace.height());
  const double scale = std::isfinite(size) && size > 0 ? size : 1.0;
  positionTolerance = options.positionTolerance * scale;
  separationMargin = 1e-9 * std::max(1.0, scale);
  timeTolerance =
      options.motionTolerance * std::max(1.0, std::isfinite(plan.makespan) ? plan.makespan : 1.0);
  for (const auto& obstacle : scene.obstacles)
    obstacleBoxes.push_back(boundingBox(obstacle.polygon));
  for (const auto& object : scene.objects)
    objectRadii.push_back(boundingRadius(object.polygon, Vec2::Zero()));
  // Between frames, states are checked at a resolution of the validator's own: never coarser
  // than the scene's default step (1 % of the workspace's shorter side), whatever max_step the
  // plan declares, so a sparse plan cannot hide a collision behind a large max_step.
  const double shorter = std::min(scene.workspace.width(), scene.workspace.height());
  sampleStep = plan.maxStep;
  if (std::isfinite(shorter) && shorter > 0.0)
    sampleStep = std::min(sampleStep, kDefaultStepFraction * shorter);
}

void ValidationContext::computeFrameStates() {
  const std::size_t n = plan.frames.size();
  armStates.resize(n);
  objectStates.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PlanFrame& f = plan.frames[k];
    const PlanFrame* previous = k > 0 ? &plan.frames[k - 1] : nullptr;
    armStates[k].reserve(scene.arms.size());
    for (std::size_t a = 0; a < scene.arms.size(); ++a)
      armStates[k].push_back(previous && previous->arms[a] == f.arms[a]
                                 ? armStates[k - 1][a]
                                 : makeArmState(scene.arms[a], f.arms[a]));
    objectStates[k].reserve(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const bool still = previous && previous->objects[o].x == f.objects[o].x &&
                         previous->objects[o].y == f.objects[o].y &&
                         previous->objects[o].theta == f.objects[o].theta;
      objectStates[k].push_back(still ? objectStates[k - 1][o]
                                      : makeObjectState(scene.objects[o], f.objects[o]));
    }
  }
}

}  // namespace mamp::sequencing::validation
