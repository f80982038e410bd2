// The cells the potential-field planner searches in a certified space: the level-0 grid, where
// some cells have been split into eight children (two per axis), and those again, down to a depth
// limit. The leaves partition the space. Two leaves are neighbours when their closed boxes touch
// (a face, an edge or a corner: the 26-neighbourhood, across levels); theta wraps around.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mamp/planners/cspace/certified_cspace.h"
#include "mamp/planners/cspace/zeroed_bytes.h"

namespace mamp::planners {

class CellTree {
 public:
  explicit CellTree(const Se2CellGrid& grid);

  const Se2CellGrid& grid() const { return grid_; }
  /// Flat slot of a level-0 cell, [theta][y][x].
  std::size_t slot(std::uint32_t x, std::uint32_t y, std::uint32_t t) const {
    return (std::size_t{t} * grid_.cellsY + y) * grid_.cellsX + x;
  }
  std::size_t slot(const CellKey& levelZero) const {
    return slot(levelZero.x(), levelZero.y(), levelZero.t());
  }

  bool isLeaf(const CellKey& key) const;
  /// Splits a leaf into its eight children, which become leaves with the classes given.
  void split(const CellKey& leaf, const std::array<CellClass, 8>& childClasses);
  /// Class of a leaf made by split (level-0 leaves: ask the CertifiedCSpace).
  CellClass childClass(const CellKey& leaf) const;
  /// The leaf containing the point of the level-`level` cell (x, y, t).
  CellKey leafAt(unsigned level, std::uint32_t x, std::uint32_t y, std::uint32_t t) const;
  /// The leaf containing a pose.
  CellKey leafOf(const Pose2& pose) const;

  /// Calls `visit(leaf)` once for each leaf touching `leaf` (not `leaf` itself).
  template <class Visit>
  void forEachNeighbour(const CellKey& leaf, Visit visit) const;

  /// Whether two leaves' closed boxes touch (or are the same leaf).
  bool touch(const CellKey& a, const CellKey& b) const;

  /// Level-0 cells that have been split, in the order they were.
  const std::vector<CellKey>& splitRoots() const { return splitRoots_; }
  std::size_t splitCount() const { return inner_.size(); }

  /// Every leaf below a split cell, depth first.
  template <class Visit>
  void forEachLeafBelow(const CellKey& inner, Visit visit) const;

 private:
  template <class Visit>
  void visitFace(const CellKey& inner, int dx, int dy, int dt, Visit& visit) const;

  Se2CellGrid grid_;
  ZeroedBytes splitLevelZero_;  // per slot: 1 when split
  std::unordered_map<CellKey, std::array<CellClass, 8>, CellKeyHash> inner_;
  std::vector<CellKey> splitRoots_;
};

template <class Visit>
void CellTree::forEachNeighbour(const CellKey& leaf, Visit visit) const {
  const unsigned level = leaf.level();
  const std::int64_t nx = std::int64_t{grid_.cellsX} << level;
  const std::int64_t ny = std::int64_t{grid_.cellsY} << level;
  const std::int64_t nt = std::int64_t{grid_.cellsTheta} << level;
  // Coarser leaves can be met through several offsets: remember the few met so far.
  std::array<CellKey, 26> seen;
  std::size_t seenCount = 0;
  for (int dt = -1; dt <= 1; ++dt)
    for (int dy = -1; dy <= 1; ++dy) {
      const std::int64_t y = std::int64_t{leaf.y()} + dy;
      if (y < 0 || y >= ny) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dt == 0) continue;
        const std::int64_t x = std::int64_t{leaf.x()} + dx;
        if (x < 0 || x >= nx) continue;
        // Wrapped by a compare, not a division: this runs 26 times an expansion.
        std::int64_t t = std::int64_t{leaf.t()} + dt;
        t = t < 0 ? t + nt : t >= nt ? t - nt : t;
        if (level == 0) {  // the common case: a level-0 neighbour that is not split
          const CellKey cell =
              CellKey::make(0, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                            static_cast<std::uint32_t>(t));
          if (splitLevelZero_[slot(cell)] == 0) {
            if (cell != leaf) visit(cell);  // one theta cell: a theta step wraps onto itself
            continue;
          }
        }
        const CellKey found = leafAt(level, static_cast<std::uint32_t>(x),
                                     static_cast<std::uint32_t>(y), static_cast<std::uint32_t>(t));
        if (found.level() < level || (found.level() == level && !isLeaf(found))) {
          if (found.level() == level) {
            // Finer than `leaf`: its descendants on the face towards `leaf`.
            visitFace(found, -dx, -dy, -dt, visit);
            continue;
          }
          bool already = false;
          for (std::size_t i = 0; i < seenCount && !already; ++i) already = seen[i] == found;
          if (already) continue;
          seen[seenCount++] = found;
        }
        if (found != leaf) visit(found);
      }
    }
}

template <class Visit>
void CellTree::visitFace(const CellKey& inner, int dx, int dy, int dt, Visit& visit) const {
  // Children whose box lies on the side (dx, dy, dt) of `inner` (0: any side along that axis).
  for (unsigned c = 0; c < 8; ++c) {
    const int cx = static_cast<int>(c & 1u), cy = static_cast<int>((c >> 1) & 1u),
              ct = static_cast<int>((c >> 2) & 1u);
    if ((dx > 0 && cx == 0) || (dx < 0 && cx == 1) || (dy > 0 && cy == 0) || (dy < 0 && cy == 1) ||
        (dt > 0 && ct == 0) || (dt < 0 && ct == 1))
      continue;
    const CellKey child = inner.child(c);
    if (isLeaf(child))
      visit(child);
    else
      visitFace(child, dx, dy, dt, visit);
  }
}

template <class Visit>
void CellTree::forEachLeafBelow(const CellKey& inner, Visit visit) const {
  for (unsigned c = 0; c < 8; ++c) {
    const CellKey child = inner.child(c);
    if (isLeaf(child))
      visit(child);
    else
      forEachLeafBelow(child, visit);
  }
}

}  // namespace mamp::planners
