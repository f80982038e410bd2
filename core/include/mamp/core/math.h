// Small 2-D math: vectors, SE(2) poses and angle arithmetic, as plain values and inline functions.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace mamp {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

/// A rigid placement in the plane: position and orientation (radians).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
};

/// Wraps an angle into [-pi, pi).
inline double wrapAngle(double angle) {
  // Most angles are already in range (fmod costs tens of instructions, and is called for every
  // joint of every interpolated arm configuration).
  if (angle >= -kPi && angle < kPi) return angle;
  double wrapped = std::fmod(angle + kPi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped - kPi;
}

/// Signed shortest rotation that takes `from` to `to`, in [-pi, pi).
inline double angleDifference(double from, double to) {
  return wrapAngle(to - from);
}

/// `v` turned by the angle whose cosine and sine are `c` and `s` (one sincos, many points).
inline Vec2 rotate(const Vec2& v, double c, double s) {
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

inline Vec2 rotate(const Vec2& v, double angle) {
  return rotate(v, std::cos(angle), std::sin(angle));
}

/// Cross product z-component of two planar vectors.
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Maps a point from the frame placed at `pose` into the world frame.
inline Vec2 transformPoint(const Pose2& pose, const Vec2& local) {
  return pose.position() + rotate(local, pose.theta);
}

/// Maps a world point into the frame placed at `pose`.
inline Vec2 inverseTransformPoint(const Pose2& pose, const Vec2& world) {
  return rotate(world - pose.position(), -pose.theta);
}

/// Linear interpolation of positions, shortest-arc interpolation of the angle.
inline Pose2 interpolate(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
          wrapAngle(a.theta + t * angleDifference(a.theta, b.theta))};
}

}  // namespace mamp
