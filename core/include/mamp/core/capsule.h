// A capsule: every point within `radius` of the segment [a, b]. Arm links are capsules.
#pragma once

#include "mamp/core/aabb.h"
#include "mamp/core/math.h"

namespace mamp {

struct Capsule {
  Vec2 a;
  Vec2 b;
  double radius = 0.0;

  Aabb2 bounds() const {
    Aabb2 box;
    box.expand(a);
    box.expand(b);
    return box.inflated(radius);
  }
};

}  // namespace mamp
