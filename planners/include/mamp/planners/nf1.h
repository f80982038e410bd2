// NF1, the simplest local-minimum-free navigation function (Latombe, Robot Motion Planning,
// ch. 7): a breadth-first wavefront from the goal cell through the free cells of a bitmap,
// 4-connected, so each free cell holds its L1 cell distance to the goal around the obstacles.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "mamp/core/occupancy_bitmap.h"

namespace mamp::planners {

class Nf1Field {
 public:
  static constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();

  /// Wavefront from the cell containing `goal` (seeded even if that cell is blocked, since
  /// conservative rasterisation can block a cell the goal itself is free in).
  Nf1Field(const OccupancyBitmap& bitmap, const Vec2& goal);

  /// Distance in cells at the cell containing `point`; kUnreached outside the bitmap, in a
  /// blocked cell or in a region the goal cannot reach.
  std::uint32_t at(const Vec2& point) const {
    const auto cell = bitmap_->cellIndexOf(point);
    return cell ? values_[*cell] : kUnreached;
  }
  std::uint32_t maxReached() const { return maxReached_; }
  const std::vector<std::uint32_t>& values() const { return values_; }

 private:
  const OccupancyBitmap* bitmap_;
  std::vector<std::uint32_t> values_;
  std::uint32_t maxReached_ = 0;
};

}  // namespace mamp::planners
