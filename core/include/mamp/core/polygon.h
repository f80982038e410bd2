// Simple polygons as plain vertex lists, and the value functions over them.
#pragma once

#include <vector>

#include "mamp/core/aabb.h"
#include "mamp/core/math.h"

namespace mamp {

/// A simple polygon, either orientation; the closing edge from the last vertex to the first is
/// implicit.
struct Polygon {
  std::vector<Vec2> vertices;

  std::size_t size() const { return vertices.size(); }
};

/// Positive for counter-clockwise vertex order.
double signedArea(const Polygon& polygon);

/// The same polygon with counter-clockwise vertex order.
Polygon counterClockwise(Polygon polygon);

/// Area centroid (the vertex mean for a degenerate polygon).
Vec2 centroid(const Polygon& polygon);

Aabb2 boundingBox(const Polygon& polygon);

/// The polygon placed at `pose` (its vertices mapped from body frame to world frame).
Polygon transformed(const Polygon& polygon, const Pose2& pose);

/// Largest distance from `center` to a vertex: the radius of a bounding disk around `center`.
double boundingRadius(const Polygon& polygon, const Vec2& center);

/// Distance from `point` to the polygon's boundary (its nearest edge). For a point inside, the
/// disk of that radius about it lies inside the polygon.
double boundaryDistance(const Polygon& polygon, const Vec2& point);

/// True when every interior angle is at most 180 degrees (within `tolerance` on the cross product).
bool isConvex(const Polygon& polygon, double tolerance = 1e-12);

/// Point-in-polygon by winding; points on the boundary count as inside.
bool containsPoint(const Polygon& polygon, const Vec2& point);

/// The convex polygon whose vertices lie on the ellipse of half-axes rx and ry about `centre`,
/// turned by `turn`, at the parameter `angles` (any order: they are sorted). Random worlds draw
/// the angles; three or more distinct ones give a convex, counter-clockwise polygon.
Polygon polygonOnEllipse(const Vec2& centre, double rx, double ry, double turn,
                         std::vector<double> angles);

}  // namespace mamp
