// Rasterisation at cell centres: which cells of a regular grid have their centre inside a convex
// polygon. The certified configuration space fills its bit rows from these spans, one row of
// cells at a time, so that no cell is tested on its own.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "mamp/core/convex_geometry.h"

namespace mamp {

/// Cell (i, j) of the grid has its centre at (originX + (i + 0.5) cellX, originY + (j + 0.5)
/// cellY).
struct CentreGrid {
  double originX = 0.0;
  double originY = 0.0;
  double cellX = 1.0;
  double cellY = 1.0;
  int cellsX = 0;
  int cellsY = 0;
};

/// A grid index from a real one, clamped to [low, high] before the conversion (no overflow).
inline int clampedIndex(double value, int low, int high) {
  if (!(value >= low)) return low;  // also NaN
  if (value > high) return high;
  return static_cast<int>(value);
}

/// Calls `span(row, first, last)` for every row with centres in the convex counter-clockwise
/// polygon grown by `margin` along its edge normals (a negative margin shrinks it): the cells
/// first..last of that row (inclusive) are those centres. The polygon's two chains are walked
/// upwards once, so a polygon costs its rows plus its vertices.
template <class SpanFn>
void forEachCentreSpan(const Polygon& convex, const CentreGrid& grid, double margin, SpanFn span) {
  const Polygon p = grownConvex(convex, margin);
  const std::size_t n = p.size();
  if (n < 3) return;
  const auto& v = p.vertices;
  if (margin < 0.0)
    // Shrinking a sliver can turn an edge around: then nothing of it is surely inside.
    for (std::size_t i = 0; i < n; ++i)
      if ((v[(i + 1) % n] - v[i]).dot(convex.vertices[(i + 1) % n] - convex.vertices[i]) <= 0.0)
        return;
  std::size_t bottom = 0, top = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (v[i].y() < v[bottom].y()) bottom = i;
    if (v[i].y() > v[top].y()) top = i;
  }
  const int firstRow =
      clampedIndex(std::ceil((v[bottom].y() - grid.originY) / grid.cellY - 0.5), 0, grid.cellsY);
  const int lastRow =
      clampedIndex(std::floor((v[top].y() - grid.originY) / grid.cellY - 0.5), -1, grid.cellsY - 1);
  // Right chain: bottom to top counter-clockwise; left chain: bottom to top clockwise.
  std::size_t right = bottom, left = bottom;
  auto xAt = [](const Vec2& a, const Vec2& b, double y) {
    return b.y() == a.y() ? std::max(a.x(), b.x())
                          : a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
  };
  auto xAtLeft = [](const Vec2& a, const Vec2& b, double y) {
    return b.y() == a.y() ? std::min(a.x(), b.x())
                          : a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
  };
  for (int row = firstRow; row <= lastRow; ++row) {
    const double y = grid.originY + (row + 0.5) * grid.cellY;
    while (right != top && v[(right + 1) % n].y() < y) right = (right + 1) % n;
    while (left != top && v[(left + n - 1) % n].y() < y) left = (left + n - 1) % n;
    const std::size_t rightNext = right == top ? right : (right + 1) % n;
    const std::size_t leftNext = left == top ? left : (left + n - 1) % n;
    const double xHigh = xAt(v[right], v[rightNext], y);
    const double xLow = xAtLeft(v[left], v[leftNext], y);
    if (xLow > xHigh) continue;
    const int first =
        clampedIndex(std::ceil((xLow - grid.originX) / grid.cellX - 0.5), 0, grid.cellsX);
    const int last =
        clampedIndex(std::floor((xHigh - grid.originX) / grid.cellX - 0.5), -1, grid.cellsX - 1);
    if (first <= last) span(row, first, last);
  }
}

}  // namespace mamp
