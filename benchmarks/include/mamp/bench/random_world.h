// Seeded random-polygon worlds for the object-query suite: convex obstacles scattered over a
// workspace, and one rod to move from the left side to the right side.
#pragma once

#include "mamp/core/scene.h"

namespace mamp::bench {

/// The same seed gives the same world. The start and goal are clear of every obstacle.
Scene randomWorld(unsigned seed, int obstacles);

}  // namespace mamp::bench
