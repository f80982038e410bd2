#include "mamp/core/convex_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mamp {

namespace {

/// Index of the lowest vertex (smallest y, then smallest x): where a Minkowski merge starts.
std::size_t lowestVertex(const Polygon& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec2& v = p.vertices[i];
    const Vec2& b = p.vertices[best];
    if (v.y() < b.y() || (v.y() == b.y() && v.x() < b.x())) best = i;
  }
  return best;
}

/// Keeps the part of a convex polygon where normal . p <= offset.
Polygon clipHalfPlane(const Polygon& convex, const Vec2& normal, double offset) {
  Polygon out;
  const std::size_t n = convex.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = convex.vertices[i];
    const Vec2& b = convex.vertices[(i + 1) % n];
    const double da = normal.dot(a) - offset, db = normal.dot(b) - offset;
    if (da <= 0.0) out.vertices.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
      out.vertices.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

}  // namespace

Polygon convexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return Polygon{points};
  // Andrew's monotone chain; collinear points are dropped (cross <= 0 pops).
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    const Vec2& p = points[i];
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return Polygon{hull};
}

Polygon negated(const Polygon& convex) {
  Polygon out;
  out.vertices.reserve(convex.size());
  for (const Vec2& v : convex.vertices) out.vertices.push_back(-v);
  return out;  // a half turn keeps the orientation
}

Polygon minkowskiSum(const Polygon& a, const Polygon& b) {
  if (a.size() == 0 || b.size() == 0) return {};
  if (a.size() < 3 || b.size() < 3) {
    // Points and segments: the hull of the pairwise sums is exact and cheap at these sizes.
    std::vector<Vec2> sums;
    for (const Vec2& p : a.vertices)
      for (const Vec2& q : b.vertices) sums.push_back(p + q);
    return convexHull(std::move(sums));
  }
  // Merge the two edge sequences by polar angle, both starting at their lowest vertex.
  const std::size_t n = a.size(), m = b.size();
  const std::size_t ia = lowestVertex(a), ib = lowestVertex(b);
  Polygon out;
  out.vertices.reserve(n + m);
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    const Vec2& pa = a.vertices[(ia + i) % n];
    const Vec2& pb = b.vertices[(ib + j) % m];
    out.vertices.push_back(pa + pb);
    const Vec2 ea = a.vertices[(ia + i + 1) % n] - pa;
    const Vec2 eb = b.vertices[(ib + j + 1) % m] - pb;
    const double turn = cross(ea, eb);
    if (j == m || (i < n && turn > 0.0))
      ++i;
    else if (i == n || turn < 0.0)
      ++j;
    else {
      ++i;
      ++j;
    }
  }
  // Parallel edges leave collinear (or, by rounding, barely reflex) vertices: drop them.
  Polygon clean;
  clean.vertices.reserve(out.size());
  const std::size_t k = out.size();
  for (std::size_t c = 0; c < k; ++c) {
    const Vec2& prev = out.vertices[(c + k - 1) % k];
    const Vec2& v = out.vertices[c];
    const Vec2& next = out.vertices[(c + 1) % k];
    const Vec2 e1 = v - prev, e2 = next - v;
    if (cross(e1, e2) > 1e-12 * e1.norm() * e2.norm()) clean.vertices.push_back(v);
  }
  if (clean.size() < 3) return convexHull(std::move(out.vertices));
  return clean;
}

Polygon centeredBox(double halfX, double halfY) {
  if (halfX <= 0.0 && halfY <= 0.0) return Polygon{{Vec2::Zero()}};
  return Polygon{{{-halfX, -halfY}, {halfX, -halfY}, {halfX, halfY}, {-halfX, halfY}}};
}

Polygon erodedConvex(const Polygon& convex, double radius, double halfX, double halfY) {
  const std::size_t n = convex.size();
  if (n < 3) return {};
  Polygon out = convex;
  for (std::size_t i = 0; i < n && out.size() >= 3; ++i) {
    const Vec2& p = convex.vertices[i];
    const Vec2 edge = convex.vertices[(i + 1) % n] - p;
    const double length = edge.norm();
    if (length == 0.0) continue;
    const Vec2 normal(edge.y() / length, -edge.x() / length);  // outward for counter-clockwise
    const double inset = radius + halfX * std::abs(normal.x()) + halfY * std::abs(normal.y());
    out = clipHalfPlane(out, normal, normal.dot(p) - inset);
  }
  if (out.size() < 3) return {};
  return convexHull(std::move(out.vertices));
}

Polygon grownConvex(const Polygon& convex, double margin) {
  const std::size_t n = convex.size();
  if (n < 3 || margin == 0.0) return convex;
  // Each vertex moves to where its two edges' shifted lines meet.
  Polygon out;
  out.vertices.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = convex.vertices[(i + n - 1) % n];
    const Vec2& v = convex.vertices[i];
    const Vec2& next = convex.vertices[(i + 1) % n];
    const Vec2 d1 = (v - prev).normalized(), d2 = (next - v).normalized();
    const Vec2 n1(d1.y(), -d1.x()), n2(d2.y(), -d2.x());
    const double c = 1.0 + n1.dot(n2);  // > 0 for a strictly convex corner
    out.vertices.push_back(v + (margin / c) * (n1 + n2));
  }
  return out;
}

Polygon sweptHull(const Polygon& piece, double low, double high) {
  // Each sub-arc of at most pi/4 lies in the triangle of its end points and the meeting point of
  // their tangents (at radius r / cos(half-angle)).
  const double span = high - low;
  const int arcs = std::max(1, static_cast<int>(std::ceil(span / (kPi / 4.0))));
  const double step = span / arcs;
  const double tangentScale = span > 0.0 ? 1.0 / std::cos(0.5 * step) : 1.0;
  std::vector<Vec2> points;
  points.reserve(piece.size() * (2 * arcs + 1));
  for (const Vec2& v : piece.vertices) {
    for (int k = 0; k <= arcs; ++k) points.push_back(rotate(v, low + k * step));
    if (span > 0.0)
      for (int k = 0; k < arcs; ++k)
        points.push_back(tangentScale * rotate(v, low + (k + 0.5) * step));
  }
  return convexHull(std::move(points));
}

double radiusAboutOrigin(const Polygon& polygon) {
  double r = 0.0;
  for (const Vec2& v : polygon.vertices) r = std::max(r, v.norm());
  return r;
}

bool convexContains(const Polygon& convex, const Vec2& point, double margin) {
  const std::size_t n = convex.size();
  if (n == 0) return false;
  if (n < 3) {
    // A point or a segment: distance to it.
    const Vec2& a = convex.vertices.front();
    const Vec2& b = convex.vertices.back();
    const Vec2 ab = b - a;
    const double t =
        ab.squaredNorm() > 0.0 ? std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (point - (a + t * ab)).norm() <= margin;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = convex.vertices[i];
    const Vec2 edge = convex.vertices[(i + 1) % n] - p;
    const double length = edge.norm();
    if (length == 0.0) continue;
    // Outward normal . (point - p) <= margin for every edge.
    if ((edge.y() * (point.x() - p.x()) - edge.x() * (point.y() - p.y())) > margin * length)
      return false;
  }
  return true;
}

namespace {

/// Whether an edge normal of `edges` separates `edges` (below) from `other` (above) by > margin.
bool someEdgeSeparates(const Polygon& edges, const Polygon& other, double margin) {
  const std::size_t n = edges.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 edge = edges.vertices[(i + 1) % n] - edges.vertices[i];
    const double length = edge.norm();
    if (!(length > 0.0)) continue;
    const Vec2 normal(edge.y() / length, -edge.x() / length);
    // Either side of the axis may hold `edges` (the winding is not assumed).
    double lowA = std::numeric_limits<double>::infinity(), highA = -lowA;
    for (const Vec2& v : edges.vertices) {
      const double d = normal.dot(v);
      lowA = std::min(lowA, d);
      highA = std::max(highA, d);
    }
    double lowB = std::numeric_limits<double>::infinity(), highB = -lowB;
    for (const Vec2& v : other.vertices) {
      const double d = normal.dot(v);
      lowB = std::min(lowB, d);
      highB = std::max(highB, d);
    }
    if (lowB - highA > margin || lowA - highB > margin) return true;
  }
  return false;
}

}  // namespace

bool separatedByEdgeNormal(const Polygon& a, const Polygon& b, double margin) {
  if (a.size() == 0 || b.size() == 0) return false;
  // A projection n . v rounds by a few ulps of |v|: far from the origin that outgrows any margin
  // fixed in workspace units, so the gap must also clear the coordinates' own rounding.
  double largest = 0.0;
  for (const Polygon* p : {&a, &b})
    for (const Vec2& v : p->vertices)
      largest = std::max({largest, std::abs(v.x()), std::abs(v.y())});
  if (!std::isfinite(largest)) return false;
  const double gap = margin + 16.0 * std::numeric_limits<double>::epsilon() * largest;
  return someEdgeSeparates(a, b, gap) || someEdgeSeparates(b, a, gap);
}

}  // namespace mamp
