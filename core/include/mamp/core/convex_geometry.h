// Convex polygons as plain vertex lists (counter-clockwise), and the operations the certified
// configuration space is built from: hulls, Minkowski sums, erosions and the hull a piece sweeps
// while it turns. Each function takes everything it needs and returns a value.
#pragma once

#include <vector>

#include "mamp/core/polygon.h"

namespace mamp {

/// Convex hull (counter-clockwise, no collinear vertices) of a point set; empty for no points.
Polygon convexHull(std::vector<Vec2> points);

/// The polygon reflected through the origin (-P), still counter-clockwise.
Polygon negated(const Polygon& convex);

/// Minkowski sum of two convex counter-clockwise polygons (either may be a single point).
Polygon minkowskiSum(const Polygon& a, const Polygon& b);

/// The axis-aligned box [-halfX, halfX] x [-halfY, halfY].
Polygon centeredBox(double halfX, double halfY);

/// The points of a convex polygon at least `radius` inside it and whose box of half-sides
/// (halfX, halfY) also lies inside: every edge moved inward by radius + halfX|nx| + halfY|ny|.
/// Empty when nothing is left.
Polygon erodedConvex(const Polygon& convex, double radius, double halfX = 0.0, double halfY = 0.0);

/// The convex polygon with every edge moved outward by `margin` (mitred corners): the region
/// convexContains(convex, p, margin) accepts.
Polygon grownConvex(const Polygon& convex, double margin);

/// A convex polygon containing every copy of the convex `piece` rotated about the origin by an
/// angle in [low, high] (high - low < 2 pi): the hull of each vertex's arc, the arcs replaced by
/// tangent polygons that contain them.
Polygon sweptHull(const Polygon& piece, double low, double high);

/// Largest distance from the origin to a vertex.
double radiusAboutOrigin(const Polygon& polygon);

/// True when `point` lies in the convex polygon grown by `margin` (a negative margin shrinks it).
/// Uses the edges' half-planes, so the margin is exact for edges and mitred at corners.
bool convexContains(const Polygon& convex, const Vec2& point, double margin = 0.0);

/// True when the normal of some edge of `a` or `b` separates the two vertex sets by a gap wider
/// than `margin` plus the rounding of the projections (16 ulps of the largest coordinate): then
/// the closed polygons share no point. Sound for any simple polygons (each lies in its vertices'
/// hull, whose projection is the vertices'), wherever they lie. Two convex polygons apart always
/// have such an axis, with a positive gap that only pairs about that close can fall under. A
/// cheap filter before an exact intersection test.
bool separatedByEdgeNormal(const Polygon& a, const Polygon& b, double margin);

}  // namespace mamp
