#include "mamp/core/occupancy_bitmap.h"

#include <algorithm>
#include <cmath>

#include "mamp/core/convex_decomposition.h"

namespace mamp {

OccupancyBitmap::OccupancyBitmap(const Aabb2& area, int cellsX, int cellsY)
    : area_(area),
      width_(cellsX),
      height_(cellsY),
      cellWidth_(area.width() / cellsX),
      cellHeight_(area.height() / cellsY),
      cells_(static_cast<std::size_t>(cellsX) * static_cast<std::size_t>(cellsY), 0) {}

std::optional<int> OccupancyBitmap::cellIndexOf(const Vec2& point) const {
  const int i = static_cast<int>(std::floor((point.x() - area_.min.x()) / cellWidth_));
  const int j = static_cast<int>(std::floor((point.y() - area_.min.y()) / cellHeight_));
  if (i < 0 || j < 0 || i >= width_ || j >= height_) {
    // Points exactly on the far edge belong to the last cell.
    if (!area_.contains(point)) return std::nullopt;
    return index(std::min(i, width_ - 1), std::min(j, height_ - 1));
  }
  return index(i, j);
}

Vec2 OccupancyBitmap::cellCenter(int i, int j) const {
  return {area_.min.x() + (i + 0.5) * cellWidth_, area_.min.y() + (j + 0.5) * cellHeight_};
}

std::size_t OccupancyBitmap::blockedCount() const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), 1));
}

void OccupancyBitmap::rasterize(const Polygon& polygon) {
  for (const auto& piece : convexDecomposition(polygon)) rasterizeConvex(piece);
}

void OccupancyBitmap::rasterizeConvex(const Polygon& convex) {
  const Aabb2 box = boundingBox(convex);
  const int rowLow =
      std::max(0, static_cast<int>(std::floor((box.min.y() - area_.min.y()) / cellHeight_)));
  const int rowHigh = std::min(
      height_ - 1, static_cast<int>(std::floor((box.max.y() - area_.min.y()) / cellHeight_)));
  const auto& v = convex.vertices;
  for (int j = rowLow; j <= rowHigh; ++j) {
    // The convex polygon cut by this row's band is convex: its x-extent is spanned by the
    // edges clipped to the band.
    const double y0 = area_.min.y() + j * cellHeight_;
    const double y1 = y0 + cellHeight_;
    double xMin = std::numeric_limits<double>::infinity();
    double xMax = -xMin;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2& p = v[k];
      const Vec2& q = v[(k + 1) % v.size()];
      const double lo = std::max(y0, std::min(p.y(), q.y()));
      const double hi = std::min(y1, std::max(p.y(), q.y()));
      if (lo > hi) continue;
      if (std::abs(q.y() - p.y()) < 1e-15) {
        xMin = std::min({xMin, p.x(), q.x()});
        xMax = std::max({xMax, p.x(), q.x()});
        continue;
      }
      for (double y : {lo, hi}) {
        const double x = p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
        xMin = std::min(xMin, x);
        xMax = std::max(xMax, x);
      }
    }
    if (xMin > xMax) continue;
    const int colLow =
        std::max(0, static_cast<int>(std::floor((xMin - area_.min.x()) / cellWidth_)));
    const int colHigh =
        std::min(width_ - 1, static_cast<int>(std::floor((xMax - area_.min.x()) / cellWidth_)));
    for (int i = colLow; i <= colHigh; ++i) block(i, j);
  }
}

void OccupancyBitmap::blockNear(const Polygon& polygon, double radius) {
  const Aabb2 box = boundingBox(polygon);
  const auto column = [&](double x) {
    return static_cast<int>(std::floor((x - area_.min.x()) / cellWidth_));
  };
  const auto row = [&](double y) {
    return static_cast<int>(std::floor((y - area_.min.y()) / cellHeight_));
  };
  const int i0 = std::max(0, column(box.min.x() - radius));
  const int i1 = std::min(width_ - 1, column(box.max.x() + radius));
  const int j0 = std::max(0, row(box.min.y() - radius));
  const int j1 = std::min(height_ - 1, row(box.max.y() + radius));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      if (blocked(i, j)) continue;
      const Vec2 centre = cellCenter(i, j);
      if (containsPoint(polygon, centre) || boundaryDistance(polygon, centre) <= radius)
        block(i, j);
    }
}

void OccupancyBitmap::blockNearBorder(double radius) {
  for (int j = 0; j < height_; ++j)
    for (int i = 0; i < width_; ++i) {
      const Vec2 c = cellCenter(i, j);
      const double inside = std::min({c.x() - area_.min.x(), area_.max.x() - c.x(),
                                      c.y() - area_.min.y(), area_.max.y() - c.y()});
      if (inside <= radius) block(i, j);
    }
}

}  // namespace mamp
