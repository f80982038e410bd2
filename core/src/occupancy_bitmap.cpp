#include "mamp/core/occupancy_bitmap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mamp/core/convex_decomposition.h"

namespace mamp {

namespace {

/// The cells [first, last] of a row or column of `cells` from fractional indices, clamped as
/// doubles (a polygon far outside the area gives indices no int holds); empty when first > last.
struct CellRange {
  int first = 0, last = -1;
};
CellRange clampedRange(double first, double last, int cells) {
  first = std::max(first, 0.0);
  last = std::min(last, cells - 1.0);
  if (!(first <= last)) return {};
  return {static_cast<int>(first), static_cast<int>(last)};
}

}  // namespace

OccupancyBitmap::OccupancyBitmap(const Aabb2& area, int cellsX, int cellsY)
    : area_(area),
      width_(cellsX),
      height_(cellsY),
      cellWidth_(area.width() / cellsX),
      cellHeight_(area.height() / cellsY),
      cells_(static_cast<std::size_t>(cellsX) * static_cast<std::size_t>(cellsY), 0) {}

std::optional<std::pair<int, int>> OccupancyBitmap::cellOf(const Vec2& point) const {
  // Tested as doubles: a point far outside (or NaN) has no int cell index.
  if (!area_.contains(point)) return std::nullopt;
  // Points exactly on the far edge belong to the last cell.
  const double i = std::floor((point.x() - area_.min.x()) / cellWidth_);
  const double j = std::floor((point.y() - area_.min.y()) / cellHeight_);
  return std::pair{static_cast<int>(std::clamp(i, 0.0, width_ - 1.0)),
                   static_cast<int>(std::clamp(j, 0.0, height_ - 1.0))};
}

std::optional<int> OccupancyBitmap::cellIndexOf(const Vec2& point) const {
  const auto cell = cellOf(point);
  if (!cell) return std::nullopt;
  return index(cell->first, cell->second);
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
  const CellRange rows =
      clampedRange(std::floor((box.min.y() - area_.min.y()) / cellHeight_),
                   std::floor((box.max.y() - area_.min.y()) / cellHeight_), height_);
  const auto& v = convex.vertices;
  for (int j = rows.first; j <= rows.last; ++j) {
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
    const CellRange columns = clampedRange(std::floor((xMin - area_.min.x()) / cellWidth_),
                                           std::floor((xMax - area_.min.x()) / cellWidth_), width_);
    for (int i = columns.first; i <= columns.last; ++i) block(i, j);
  }
}

void OccupancyBitmap::blockCentresBetween(int j, double xLow, double xHigh) {
  // Centres at x0 + (i + 0.5) w in [xLow, xHigh].
  const CellRange columns =
      clampedRange(std::ceil((xLow - area_.min.x()) / cellWidth_ - 0.5),
                   std::floor((xHigh - area_.min.x()) / cellWidth_ - 0.5), width_);
  for (int i = columns.first; i <= columns.last; ++i) block(i, j);
}

void OccupancyBitmap::blockNear(const Polygon& polygon, double radius) {
  for (const auto& piece : convexDecomposition(polygon)) blockNearConvex(piece, radius);
}

void OccupancyBitmap::blockNearConvex(const Polygon& convex, double radius) {
  // The centres within `radius` of a convex piece form a convex region, the piece grown by a
  // disk, so each row's centres are one interval. Its ends lie on the region's boundary: on an
  // edge moved out by `radius` or on a vertex's circle, both inside the region, so the interval
  // is the span of where the row's line meets them.
  const double r = std::max(radius, 0.0);
  const Polygon piece = counterClockwise(convex);
  const auto& v = piece.vertices;
  const Aabb2 box = boundingBox(piece);
  const double lowest = (box.min.y() - r - area_.min.y()) / cellHeight_ - 0.5;
  const double highest = (box.max.y() + r - area_.min.y()) / cellHeight_ - 0.5;
  const CellRange rows = clampedRange(std::ceil(lowest), std::floor(highest), height_);
  for (int j = rows.first; j <= rows.last; ++j) {
    const double y = cellCenter(0, j).y();
    double xLow = std::numeric_limits<double>::infinity(), xHigh = -xLow;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2& p = v[k];
      const double dy = y - p.y();
      if (std::abs(dy) <= r) {
        const double dx = std::sqrt(std::max(r * r - dy * dy, 0.0));
        xLow = std::min(xLow, p.x() - dx);
        xHigh = std::max(xHigh, p.x() + dx);
      }
      const Vec2& q = v[(k + 1) % v.size()];
      const Vec2 edge = q - p;
      const double length = edge.norm();
      if (length <= 0.0 || edge.y() == 0.0) continue;  // its moved ends lie on the circles
      const Vec2 out = Vec2(edge.y(), -edge.x()) * (r / length);  // outward: counter-clockwise
      const Vec2 a = p + out, b = q + out;
      if ((y - a.y()) * (y - b.y()) > 0.0) continue;
      const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      xLow = std::min(xLow, x);
      xHigh = std::max(xHigh, x);
    }
    if (xLow <= xHigh) blockCentresBetween(j, xLow, xHigh);
  }
}

void OccupancyBitmap::blockNearBorder(double radius) {
  // The columns near the left and right sides are the same in every row.
  for (int j = 0; j < height_; ++j) {
    const double y = cellCenter(0, j).y();
    if (std::min(y - area_.min.y(), area_.max.y() - y) <= radius) {
      blockCentresBetween(j, area_.min.x(), area_.max.x());
      continue;
    }
    blockCentresBetween(j, area_.min.x(), area_.min.x() + radius);
    blockCentresBetween(j, area_.max.x() - radius, area_.max.x());
  }
}

}  // namespace mamp
