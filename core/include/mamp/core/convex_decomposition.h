// Splits a simple polygon into convex pieces for the collision engine.
#pragma once

#include <vector>

#include "mamp/core/polygon.h"

namespace mamp {

/// Ear-clipping triangulation of a simple polygon (either orientation). The triangles are
/// counter-clockwise and cover the polygon exactly.
std::vector<Polygon> triangulate(const Polygon& polygon);

/// Hertel-Mehlhorn: triangulate, then drop every diagonal whose removal keeps the merged piece
/// convex. At most four times the optimal number of pieces, and usually far fewer than the
/// triangles; convex input comes back as a single piece.
std::vector<Polygon> convexDecomposition(const Polygon& polygon);

}  // namespace mamp
