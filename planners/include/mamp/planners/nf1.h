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
    const auto cell = bitmap_->cellOf(point);
    if (!cell) return kUnreached;
    const std::uint32_t v =
        framed_[static_cast<std::size_t>(cell->second + 1) * stride_ + cell->first + 1];
    return v >= kBlocked ? kUnreached : v;
  }
  std::uint32_t maxReached() const { return maxReached_; }
  /// Every cell's distance, row by row (as at() gives them).
  std::vector<std::uint32_t> values() const;

 private:
  static constexpr std::uint32_t kBlocked = kUnreached - 1;
  const OccupancyBitmap* bitmap_;
  // The bitmap framed by blocked cells (the wave needs no bounds test), blocked cells kBlocked.
  std::size_t stride_;
  std::vector<std::uint32_t> framed_;
  std::uint32_t maxReached_ = 0;
};

}  // namespace mamp::planners
