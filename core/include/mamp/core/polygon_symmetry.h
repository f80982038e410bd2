// Turns that map a polygon onto itself. A body with such a symmetry has the same configuration-
// space obstacles at orientations that differ by the turn, so a C-space needs only the slices of
// one period of orientations.
#pragma once

#include "mamp/core/polygon.h"

namespace mamp {

/// The order of the rotational symmetry about the body frame's origin that `polygon` has within
/// `tolerance`: 4 when a quarter turn maps it onto itself, 2 a half turn, else 1. A turn counts
/// when it takes every vertex to within `tolerance` of the vertex a fixed number of places on
/// (the same polygon, not only the same vertices), so the turned outline is the original to
/// within `tolerance`. Only the turns that need no trigonometry are tried.
unsigned rotationalSymmetryOrder(const Polygon& polygon, double tolerance);

}  // namespace mamp
