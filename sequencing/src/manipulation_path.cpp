#include "mamp/sequencing/manipulation_path.h"

#include <algorithm>
#include <cmath>

namespace mamp::sequencing {

bool Motion::movesArm(int arm) const {
  return std::find(arms.begin(), arms.end(), arm) != arms.end();
}

double jointTravelTime(const ArmConfig& from, const ArmConfig& to, double maxJointSpeed) {
  double largest = 0.0;
  for (int j = 0; j < 3; ++j)
    largest = std::max(largest, std::abs(angleDifference(from[j], to[j])));
  return largest / maxJointSpeed;
}

std::vector<ArmConfig> carryConfigsAt(const Scene& scene, const Motion& motion, std::size_t w,
                                      double f) {
  if (f <= 0.0) return motion.configs[w];
  if (f >= 1.0) return motion.configs[w + 1];
  std::vector<ArmConfig> configs;
  configs.reserve(motion.arms.size());
  for (std::size_t k = 0; k < motion.arms.size(); ++k)
    configs.push_back(carryConfigAt(scene, motion, w, f, k));
  return configs;
}

ArmConfig carryConfigAt(const Scene& scene, const Motion& motion, std::size_t w, double f,
                        std::size_t k) {
  if (f <= 0.0) return motion.configs[w][k];
  if (f >= 1.0) return motion.configs[w + 1][k];
  const Pose2 pose = interpolate(motion.objectPoses[w], motion.objectPoses[w + 1], f);
  const auto q = holdConfiguration(scene, motion.object, pose, motion.grasp.holds[k]);
  return q ? *q : interpolate(motion.configs[w][k], motion.configs[w + 1][k], f);
}

namespace {

/// Sub-intervals per carry interval at which the inverse-kinematics path is sampled for timing.
constexpr int kCarrySamples = 8;

/// A bound on how fast (radians per unit of the interpolation fraction) any joint of the carry
/// turns between waypoints w and w + 1. The arms follow inverse kinematics of the interpolated
/// object pose, not the joint chord, so a joint's rate varies along the interval and peaks above
/// the chord's average. The path is sampled at kCarrySamples sub-intervals: the largest
/// sub-chord rate, plus the largest change of rate between neighbouring sub-intervals (about
/// twice what a rate can rise within one), bounds the peak.
double carryRate(const Scene& scene, const Motion& motion, std::size_t w) {
  std::vector<std::vector<ArmConfig>> q;
  for (int i = 0; i <= kCarrySamples; ++i)
    q.push_back(carryConfigsAt(scene, motion, w, static_cast<double>(i) / kCarrySamples));
  double rate = 0.0;
  for (std::size_t k = 0; k < motion.arms.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      double largest = 0.0, bend = 0.0, previous = 0.0;
      for (int i = 0; i < kCarrySamples; ++i) {
        const double d = angleDifference(q[i][k][j], q[i + 1][k][j]);
        largest = std::max(largest, std::abs(d));
        if (i > 0) bend = std::max(bend, std::abs(d - previous));
        previous = d;
      }
      rate = std::max(rate, kCarrySamples * (largest + bend));
    }
  }
  return rate;
}

/// Waypoint times from interval durations: each interval lasts as long as its slowest joint
/// chord, or `atLeast(w)` (the interval from waypoint w - 1 to w) when that is longer.
template <typename Lower>
void timeWaypoints(Motion& motion, double maxJointSpeed, Lower atLeast) {
  motion.times.assign(motion.configs.size(), 0.0);
  for (std::size_t w = 1; w < motion.configs.size(); ++w) {
    double step = atLeast(w);
    for (std::size_t k = 0; k < motion.arms.size(); ++k)
      step = std::max(
          step, jointTravelTime(motion.configs[w - 1][k], motion.configs[w][k], maxJointSpeed));
    motion.times[w] = motion.times[w - 1] + step;
  }
}

}  // namespace

void timeMotion(const Scene& scene, Motion& motion, double maxJointSpeed) {
  if (motion.kind != Motion::Kind::Carry || motion.objectPoses.size() != motion.configs.size()) {
    timeMotion(motion, maxJointSpeed);
    return;
  }
  timeWaypoints(motion, maxJointSpeed,
                [&](std::size_t w) { return carryRate(scene, motion, w - 1) / maxJointSpeed; });
}

void timeMotion(Motion& motion, double maxJointSpeed) {
  timeWaypoints(motion, maxJointSpeed, [](std::size_t) { return 0.0; });
}

}  // namespace mamp::sequencing
