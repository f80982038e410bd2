#include "mamp/core/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mamp {

double signedArea(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  double twiceArea = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) twiceArea += cross(v[i], v[(i + 1) % n]);
  return 0.5 * twiceArea;
}

Polygon counterClockwise(Polygon polygon) {
  if (signedArea(polygon) < 0.0) std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

Vec2 centroid(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  if (v.empty()) return Vec2::Zero();
  const double area = signedArea(polygon);
  if (std::abs(area) < 1e-15) {
    Vec2 mean = Vec2::Zero();
    for (const auto& p : v) mean += p;
    return mean / static_cast<double>(v.size());
  }
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % n];
    sum += (p + q) * cross(p, q);
  }
  return sum / (6.0 * area);
}

Aabb2 boundingBox(const Polygon& polygon) {
  Aabb2 box;
  for (const auto& p : polygon.vertices) box.expand(p);
  return box;
}

Polygon transformed(const Polygon& polygon, const Pose2& pose) {
  Polygon out;
  out.vertices.reserve(polygon.vertices.size());
  for (const auto& p : polygon.vertices) out.vertices.push_back(transformPoint(pose, p));
  return out;
}

double boundingRadius(const Polygon& polygon, const Vec2& center) {
  double radius = 0.0;
  for (const auto& p : polygon.vertices) radius = std::max(radius, (p - center).norm());
  return radius;
}

double boundaryDistance(const Polygon& polygon, const Vec2& point) {
  const auto& v = polygon.vertices;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2 edge = v[(i + 1) % v.size()] - a;
    const double length2 = edge.squaredNorm();
    const double along =
        length2 > 0.0 ? std::clamp((point - a).dot(edge) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (point - (a + along * edge)).norm());
  }
  return best;
}

bool isConvex(const Polygon& polygon, double tolerance) {
  const auto& v = polygon.vertices;
  const std::size_t n = v.size();
  if (n < 3) return false;
  const double orientation = signedArea(polygon) >= 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2& c = v[(i + 2) % n];
    if (orientation * cross(b - a, c - b) < -tolerance) return false;
  }
  return true;
}

bool containsPoint(const Polygon& polygon, const Vec2& point) {
  const auto& v = polygon.vertices;
  const std::size_t n = v.size();
  int winding = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const double side = cross(b - a, point - a);
    // On the edge itself: inside by convention.
    if (std::abs(side) <= 1e-12 * std::max(1.0, (b - a).squaredNorm()) &&
        (point - a).dot(point - b) <= 0.0)
      return true;
    if (a.y() <= point.y()) {
      if (b.y() > point.y() && side > 0.0) ++winding;
    } else if (b.y() <= point.y() && side < 0.0) {
      --winding;
    }
  }
  return winding != 0;
}

Polygon polygonOnEllipse(const Vec2& centre, double rx, double ry, double turn,
                         std::vector<double> angles) {
  std::sort(angles.begin(), angles.end());
  Polygon polygon;
  for (double a : angles)
    polygon.vertices.push_back(centre + rotate(Vec2(rx * std::cos(a), ry * std::sin(a)), turn));
  return polygon;
}

}  // namespace mamp
