// Dropping the vertices of a ring that add nothing to its shape: collinear and repeated ones.
#pragma once

#include <vector>

#include "mamp/core/math.h"

namespace mamp {

/// The open ring (no closing vertex) without the vertices that lie within `tolerance` of the
/// segment joining their neighbours, repeated until none is left; never fewer than 3 vertices.
std::vector<Vec2> dropCollinearVertices(std::vector<Vec2> ring, double tolerance);

}  // namespace mamp
