// Axis-aligned boxes in the plane, used as cheap filters before exact tests.
#pragma once

#include <algorithm>
#include <limits>

#include "mamp/core/math.h"

namespace mamp {

struct Aabb2 {
  Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool empty() const { return min.x() > max.x() || min.y() > max.y(); }
  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }

  void expand(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void expand(const Aabb2& other) {
    min = min.cwiseMin(other.min);
    max = max.cwiseMax(other.max);
  }
  Aabb2 inflated(double margin) const {
    return {min - Vec2(margin, margin), max + Vec2(margin, margin)};
  }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  bool contains(const Aabb2& other) const { return contains(other.min) && contains(other.max); }
  bool overlaps(const Aabb2& other) const {
    return min.x() <= other.max.x() && other.min.x() <= max.x() && min.y() <= other.max.y() &&
           other.min.y() <= max.y();
  }
};

}  // namespace mamp
