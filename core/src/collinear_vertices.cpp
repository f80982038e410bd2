#include "mamp/core/collinear_vertices.h"

#include <algorithm>

namespace mamp {

namespace {

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<Vec2> dropCollinearVertices(std::vector<Vec2> ring, double tolerance) {
  bool changed = true;
  while (changed && ring.size() > 3) {
    changed = false;
    std::vector<Vec2> kept;
    kept.reserve(ring.size());
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      // The neighbours are the last kept vertex and the next one not yet looked at.
      const Vec2& previous = kept.empty() ? ring[n - 1] : kept.back();
      const Vec2& next = i + 1 < n ? ring[i + 1] : (kept.empty() ? ring[0] : kept.front());
      const std::size_t remaining = n - (i - kept.size());
      if (remaining > 3 && distanceToSegment(ring[i], previous, next) <= tolerance) {
        changed = true;
        continue;
      }
      kept.push_back(ring[i]);
    }
    ring = std::move(kept);
  }
  return ring;
}

}  // namespace mamp
