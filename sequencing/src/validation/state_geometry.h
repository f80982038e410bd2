// The geometry of one state (a frame, or an interpolated state between two): every object inside
// the workspace and clear of the obstacles and of the other objects, no two arms' link capsules
// touching. Exact Boost.Geometry predicates (mamp::exact) after bounding-box filters.
#pragma once

#include <vector>

#include "validation/validation_context.h"

namespace mamp::sequencing::validation {

/// The bodies of one state, by pointer into frame states or scratch states. `movingObjects` and
/// `movingArms` (null: everything) restrict the checks to what may have changed since the last
/// checked state.
struct StateView {
  std::vector<const ObjectState*> objects;
  std::vector<const ArmState*> arms;
  const std::vector<char>* movingObjects = nullptr;
  const std::vector<char>* movingArms = nullptr;
};

void checkStateGeometry(ValidationContext& context, double t, const CheckPoint& where,
                        const StateView& state);

/// The bodies of frame k, all of them checked.
StateView frameView(const ValidationContext& context, int k);

}  // namespace mamp::sequencing::validation
