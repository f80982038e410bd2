// The geometry of one state (a frame, or an interpolated state between two): every object inside
// the workspace and clear of the obstacles and of the other objects, no two arms' link capsules
// touching. Exact Boost.Geometry predicates (mamp::exact) after bounding-box filters and, for
// polygons, a separating-axis filter.
#pragma once

#include "validation/validation_context.h"

namespace mamp::sequencing::validation {

void checkStateGeometry(ValidationContext& context, double t, const CheckPoint& where,
                        const StateView& state);

/// The bodies of frame k, all of them checked, into `view` (its storage reused).
void frameView(const ValidationContext& context, int k, StateView& view);

}  // namespace mamp::sequencing::validation
