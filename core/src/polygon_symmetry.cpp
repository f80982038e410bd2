#include "mamp/core/polygon_symmetry.h"

#include <cmath>

namespace mamp {

namespace {

/// Whether `turn` maps the vertex cycle onto itself, shifted by some number of places.
template <class Turn>
bool mapsOntoItself(const std::vector<Vec2>& v, double tolerance, Turn turn) {
  const std::size_t n = v.size();
  auto near = [&](const Vec2& a, const Vec2& b) {
    return std::abs(a.x() - b.x()) <= tolerance && std::abs(a.y() - b.y()) <= tolerance;
  };
  for (std::size_t shift = 0; shift < n; ++shift) {
    if (!near(turn(v[0]), v[shift])) continue;
    bool all = true;
    for (std::size_t i = 1; i < n && all; ++i) all = near(turn(v[i]), v[(i + shift) % n]);
    if (all) return true;
  }
  return false;
}

}  // namespace

unsigned rotationalSymmetryOrder(const Polygon& polygon, double tolerance) {
  const std::vector<Vec2>& v = polygon.vertices;
  if (v.size() < 3 || !(tolerance >= 0.0)) return 1;
  const bool half =
      mapsOntoItself(v, tolerance, [](const Vec2& p) { return Vec2(-p.x(), -p.y()); });
  if (!half) return 1;
  const bool quarter =
      mapsOntoItself(v, tolerance, [](const Vec2& p) { return Vec2(-p.y(), p.x()); });
  return quarter ? 4 : 2;
}

}  // namespace mamp
