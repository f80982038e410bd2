// Exact 2-D predicates built on Boost.Geometry. They are independent of the FCL collision path on
// purpose: the scene loader, the plan validator and the collision property tests use them as the
// reference the planner's fast checks are measured against.
#pragma once

#include <optional>
#include <string>

#include "mamp/core/capsule.h"
#include "mamp/core/polygon.h"

namespace mamp::exact {

/// Why a polygon is unusable (too few vertices, zero area, self-intersecting, spikes, ...), or
/// nothing when it is a valid simple polygon.
std::optional<std::string> polygonDefect(const Polygon& polygon);

/// True when the two closed polygons share at least one point (touching counts).
bool polygonsIntersect(const Polygon& a, const Polygon& b);

/// Euclidean distance between two polygons (0 when they intersect).
double polygonDistance(const Polygon& a, const Polygon& b);

/// True when every point of the polygon lies in the closed box.
bool polygonWithinBox(const Polygon& polygon, const Aabb2& box);

/// True when the point lies in the closed polygon.
bool pointInPolygon(const Vec2& point, const Polygon& polygon);

/// The polygon grown outwards by `distance` with mitred corners (Boost.Geometry buffer), so that
/// it contains every point within `distance` of the original. A polygon whose growth leaves
/// holes or several parts is answered by its outer boundary.
Polygon offsetPolygon(const Polygon& polygon, double distance);

/// Distance between the segments [a0, a1] and [b0, b1].
double segmentDistance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

/// Distance between the capsules' surfaces (0 when they overlap).
double capsuleDistance(const Capsule& a, const Capsule& b);

inline bool capsulesIntersect(const Capsule& a, const Capsule& b) {
  return capsuleDistance(a, b) <= 0.0;
}

}  // namespace mamp::exact
