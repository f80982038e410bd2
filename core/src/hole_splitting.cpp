#include "mamp/core/hole_splitting.h"

#include <algorithm>
#include <optional>

#include "mamp/core/collinear_vertices.h"

namespace mamp {

namespace {

void addRingEdges(const std::vector<Vec2>& ring, bool counterClockwiseWanted,
                  std::vector<DirectedEdge>& out) {
  const bool isCcw = signedArea(Polygon{ring}) > 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    if (isCcw == counterClockwiseWanted)
      out.push_back({a, b});
    else
      out.push_back({b, a});
  }
}

/// A vertical line through the ring: between the two middle x values of its vertices, so
/// strictly inside its x range and through none of its vertices (on the grid when a grid value
/// lies between them, for short numbers).
std::optional<double> cutThrough(const std::vector<Vec2>& ring, const DecimalGrid& grid) {
  std::vector<double> xs;
  for (const auto& p : ring) xs.push_back(p.x());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  if (xs.size() < 2) return std::nullopt;
  const std::size_t m = xs.size() / 2;
  const double mid = 0.5 * (xs[m - 1] + xs[m]);
  const double snapped = grid.snap(mid);
  return snapped > xs[m - 1] && snapped < xs[m] ? snapped : mid;
}

}  // namespace

std::vector<Polygon> splitHoles(const PolygonWithHoles& polygon) {
  if (polygon.holes.empty()) return {polygon.outer};
  const Aabb2 bounds = boundingBox(polygon.outer);
  const double extent = std::max(bounds.width(), bounds.height());
  const DecimalGrid grid = DecimalGrid::forExtent(extent);
  std::vector<DirectedEdge> edges;
  addRingEdges(polygon.outer.vertices, true, edges);
  std::vector<double> cuts;
  for (const auto& hole : polygon.holes) {
    addRingEdges(hole.vertices, false, edges);
    if (auto cut = cutThrough(hole.vertices, grid)) cuts.push_back(*cut);
  }
  // One round suffices (every hole is crossed by its cut); a ring still clockwise after it
  // would come from a hole pinched against a cut, and gets a cut of its own.
  for (int round = 0;; ++round) {
    std::vector<Polygon> pieces;
    bool again = false;
    for (const auto& ring : regionRings(edges, cuts, grid)) {
      if (signedArea(Polygon{ring}) > 0.0) {
        pieces.push_back(Polygon{dropCollinearVertices(ring, 1e-6 * extent)});
      } else if (round < 4) {
        if (auto cut = cutThrough(ring, grid)) {
          cuts.push_back(*cut);
          again = true;
        }
      }
    }
    if (!again) return pieces;
  }
}

}  // namespace mamp
