// The union of oriented boundaries by a slab sweep: the region of the points of winding number
// > 0 of a set of directed edges, traced into rings. It merges the projected triangles of a mesh
// and splits polygons along vertical cuts (core/hole_splitting.h). It replaces
// boost::geometry::union_, which in Boost 1.74 loses pieces of meshes whose faces overlap in
// thin slivers (an extrusion whose top face is offset from its bottom face).
#pragma once

#include <array>
#include <vector>

#include "mamp/core/decimal_grid.h"
#include "mamp/core/polygon.h"

namespace mamp {

/// A polygon with holes: the outer ring counter-clockwise, the holes clockwise, all simple and
/// without the closing vertex.
struct PolygonWithHoles {
  Polygon outer;
  std::vector<Polygon> holes;

  double area() const;  // the outer area minus the holes' areas
};

/// A directed edge of an oriented boundary: the region lies on its left.
struct DirectedEdge {
  Vec2 from, to;
};

/// The rings (open vertex lists, counter-clockwise around the region, clockwise around its
/// holes) bounding the points of winding number > 0 of `edges`, with the region cut along the
/// vertical lines x = c for every c in `cuts` (both sides keep their boundary there, so the
/// pieces touch along the cuts).
///
/// The plane is cut into vertical slabs at every vertex's x, every cut and every crossing of two
/// edges, so that inside a slab no two edges cross and the edges spanning it are ordered by y.
/// In each slab a sweep upwards counts windings and yields the covered intervals. The boundary
/// is the intervals' bottom and top edges and, on each slab line, the vertical pieces covered on
/// one side only. Its points are snapped to `grid` and identified by their grid coordinates, so
/// that it is a balanced directed graph, traced into rings turning as far left as possible at
/// every vertex, which keeps touching parts apart. Only comparisons and the y of an edge at a
/// given x are computed: nearly coincident edges can move the boundary by a rounding error but
/// cannot make a piece of the region disappear.
std::vector<std::vector<Vec2>> regionRings(const std::vector<DirectedEdge>& edges,
                                           const std::vector<double>& cuts,
                                           const DecimalGrid& grid);

/// Outer rings (counter-clockwise) with the holes (clockwise) each lies in: a hole belongs to the
/// smallest outer ring around the middle of its longest edge. A hole inside no ring (a numerical
/// crumb) is dropped.
std::vector<PolygonWithHoles> assembleParts(const std::vector<std::vector<Vec2>>& rings);

using Triangle2 = std::array<Vec2, 3>;

/// The union of the triangles (either orientation; degenerate ones add nothing) as
/// interior-disjoint polygons with holes, on `grid`.
std::vector<PolygonWithHoles> unionOfTriangles(const std::vector<Triangle2>& triangles,
                                               const DecimalGrid& grid);

}  // namespace mamp
