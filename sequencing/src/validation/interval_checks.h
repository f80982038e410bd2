// The checks of the motion between two consecutive frames: the frame density bound, the joint
// speed bound, and the geometry of interpolated states strictly between the frames (joint
// interpolation for arms, SE(2) interpolation for objects), taken so densely that nothing moves
// more than substepFraction * min(max_step, the scene's default step) from one to the next.
#pragma once

#include "validation/validation_context.h"

namespace mamp::sequencing::validation {

/// No point of an arm link or an object moves more than max_step between frames k and k + 1.
void checkFrameDensity(ValidationContext& context, int k);
/// No joint turns faster than the plan's max_joint_speed between frames k and k + 1.
void checkJointSpeed(ValidationContext& context, int k);
/// The geometry of the interpolated states strictly between frames k and k + 1.
void checkStatesBetween(ValidationContext& context, int k);

}  // namespace mamp::sequencing::validation
