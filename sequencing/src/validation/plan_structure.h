// The checks of the plan as a whole, made once: it fits the scene (counts, indices, finite
// numbers), its sequence lists every object once, its events are sorted and inside the plan, its
// frames run from 0 to the makespan, and its first and last frames are the scene's initial and
// final states.
#pragma once

#include "validation/validation_context.h"

namespace mamp::sequencing::validation {

/// One entry per arm and object in every frame, valid indices, finite numbers; marks the usable
/// events. Returns false when the frames cannot be checked further.
bool checkPlanStructure(ValidationContext& context);
void checkSequence(ValidationContext& context);
/// Events sorted and inside [0, makespan]; fills context.sortedEvents.
void checkEventOrder(ValidationContext& context);
void checkFrameTiming(ValidationContext& context);
/// Objects at their initial poses in the first frame; at their goals, arms at rest and holding
/// nothing in the last.
void checkInitialAndFinalStates(ValidationContext& context);

}  // namespace mamp::sequencing::validation
