// Splitting a polygon with holes into simple polygons, for formats (the scene's obstacles) whose
// polygons cannot have holes.
#pragma once

#include <vector>

#include "mamp/core/region_union.h"

namespace mamp {

/// Simple polygons without holes whose union is the polygon and whose interiors are disjoint:
/// the polygon is cut along a vertical line through every hole, at an x between the two middle
/// x values of the hole's vertices (so the line crosses the hole and meets none of its
/// vertices), which opens each hole onto a cut; neighbouring pieces touch along the cuts.
/// Vertices are kept on the decimal grid of the polygon's extent (core/decimal_grid.h), and
/// collinear ones are dropped within 1e-6 of the extent. A polygon without holes comes back as
/// itself.
std::vector<Polygon> splitHoles(const PolygonWithHoles& polygon);

}  // namespace mamp
