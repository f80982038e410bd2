// One factor on every planner time limit, from the environment: MAMP_TIME_SCALE. A build that
// runs many times slower than a release build (sanitizers, valgrind) sets it so that time-limited
// queries keep the chance they have in a release build; scripts/sanitize-tests.sh does. Figures
// measured under a scale are not comparable with unscaled ones.
#pragma once

namespace mamp::planners {

/// MAMP_TIME_SCALE, 1 when unset. Throws InputError naming the variable unless it is a number
/// from 1 to 1000.
double plannerTimeScale();

}  // namespace mamp::planners
