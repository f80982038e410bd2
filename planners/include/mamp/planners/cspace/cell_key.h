// The cells of a certified SE(2) configuration space: level 0 is the StateGrid's x, y, theta
// grid; each level below halves every side of its parent. A cell is named by its level and its
// integer coordinates at that level, packed into one 64-bit word.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>

#include "mamp/core/c_obstacles.h"
#include "mamp/core/math.h"

namespace mamp::planners {

struct CellKey {
  static constexpr unsigned kCoordinateBits = 20;
  static constexpr std::uint64_t kMask = (std::uint64_t{1} << kCoordinateBits) - 1;
  static constexpr unsigned kMaxLevel = 8;

  std::uint64_t bits = 0;

  static CellKey make(unsigned level, std::uint32_t x, std::uint32_t y, std::uint32_t t) {
    return {(std::uint64_t{level} << 60) | (std::uint64_t{t} << 40) | (std::uint64_t{y} << 20) |
            std::uint64_t{x}};
  }
  unsigned level() const { return static_cast<unsigned>(bits >> 60); }
  std::uint32_t x() const { return static_cast<std::uint32_t>(bits & kMask); }
  std::uint32_t y() const { return static_cast<std::uint32_t>((bits >> 20) & kMask); }
  std::uint32_t t() const { return static_cast<std::uint32_t>((bits >> 40) & kMask); }
  CellKey parent() const { return make(level() - 1, x() >> 1, y() >> 1, t() >> 1); }
  /// Child 0..7: bit 0 picks the upper x half, bit 1 the upper y half, bit 2 the upper theta half.
  CellKey child(unsigned index) const {
    return make(level() + 1, 2 * x() + (index & 1u), 2 * y() + ((index >> 1) & 1u),
                2 * t() + ((index >> 2) & 1u));
  }
  /// The level-0 cell that contains this one.
  CellKey root() const {
    const unsigned l = level();
    return make(0, x() >> l, y() >> l, t() >> l);
  }
  bool operator==(const CellKey& other) const { return bits == other.bits; }
  bool operator!=(const CellKey& other) const { return bits != other.bits; }
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& key) const {
    std::uint64_t z = key.bits + 0x9e3779b97f4a7c15ull;  // splitmix64 finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<std::size_t>(z ^ (z >> 31));
  }
};

/// The geometry of level-0 cells: x and y boxes over the workspace, theta intervals from -pi.
struct Se2CellGrid {
  double x0 = 0.0, y0 = 0.0;  // the grid's lower corner
  double cellX = 1.0, cellY = 1.0, cellTheta = 1.0;
  std::uint32_t cellsX = 1, cellsY = 1, cellsTheta = 4;

  std::size_t levelZeroCount() const { return std::size_t{cellsX} * cellsY * cellsTheta; }
  /// Row-major index of a level-0 cell (x fastest), as the StateGrid numbers it (x, y, theta).
  std::size_t levelZeroIndex(const CellKey& key) const {
    const CellKey r = key.root();
    return (std::size_t{r.x()} * cellsY + r.y()) * cellsTheta + r.t();
  }
  std::uint32_t cellsAt(std::uint32_t cells, unsigned level) const { return cells << level; }

  /// 2^-level, exactly (a power of two), without ldexp's call: centres are worked out per push.
  static double levelScale(unsigned level) { return 1.0 / static_cast<double>(1u << level); }
  Pose2 centre(const CellKey& key) const {
    const double scale = levelScale(key.level());
    return {x0 + (key.x() + 0.5) * cellX * scale, y0 + (key.y() + 0.5) * cellY * scale,
            -kPi + (key.t() + 0.5) * cellTheta * scale};
  }
  CellShape shape(const CellKey& key) const {
    const double scale = levelScale(key.level());
    const double low = -kPi + key.t() * cellTheta * scale;
    return {0.5 * cellX * scale, 0.5 * cellY * scale, low, low + cellTheta * scale};
  }
  /// The level-0 cell containing a pose (clamped to the grid; the angle wraps).
  CellKey levelZeroCellOf(const Pose2& pose) const;
};

}  // namespace mamp::planners
