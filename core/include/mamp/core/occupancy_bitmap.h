// A workspace bitmap: a regular grid of cells over a rectangle, each free or blocked. Obstacles are
// rasterised conservatively (every cell a polygon touches is blocked), so a point in a free cell
// is truly free. The potential-field planner computes its navigation functions on it.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "mamp/core/polygon.h"

namespace mamp {

class OccupancyBitmap {
 public:
  OccupancyBitmap(const Aabb2& area, int cellsX, int cellsY);

  int width() const { return width_; }
  int height() const { return height_; }
  const Aabb2& area() const { return area_; }
  double cellWidth() const { return cellWidth_; }
  double cellHeight() const { return cellHeight_; }
  int index(int i, int j) const { return j * width_ + i; }

  bool blocked(int i, int j) const { return cells_[index(i, j)] != 0; }
  void block(int i, int j) { cells_[index(i, j)] = 1; }
  /// The cell containing `point`, or nothing outside the area.
  std::optional<int> cellIndexOf(const Vec2& point) const;
  /// The same cell as its column and row.
  std::optional<std::pair<int, int>> cellOf(const Vec2& point) const;
  Vec2 cellCenter(int i, int j) const;
  std::size_t blockedCount() const;

  /// Blocks every cell the polygon touches (any simple polygon; non-convex ones are decomposed).
  void rasterize(const Polygon& polygon);
  /// Same, for a polygon already known to be convex.
  void rasterizeConvex(const Polygon& convex);
  /// Blocks every cell whose centre lies in the polygon or within `radius` of it.
  void blockNear(const Polygon& polygon, double radius);
  /// Same, for a polygon already known to be convex.
  void blockNearConvex(const Polygon& convex, double radius);
  /// Blocks every cell whose centre lies within `radius` of the area's border.
  void blockNearBorder(double radius);

 private:
  /// Blocks the cells of row `j` whose centres' x lies in [xLow, xHigh].
  void blockCentresBetween(int j, double xLow, double xHigh);

  Aabb2 area_;
  int width_;
  int height_;
  double cellWidth_;
  double cellHeight_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace mamp
