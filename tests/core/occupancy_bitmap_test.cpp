// OccupancyBitmap: cell addressing, and conservative rasterisation of convex and non-convex
// polygons. Every cell holding a point of the polygon must be blocked (so a point in a free cell
// is truly free); a blocked cell must touch the polygon, and no cell farther than a cell diagonal
// from it may be blocked. The references are Boost.Geometry's point-in-polygon and distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/occupancy_bitmap.h"
#include "support/test_budget.h"

namespace mamp {
namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Polygon cellPolygon(const OccupancyBitmap& map, int i, int j) {
  const Vec2 c = map.cellCenter(i, j);
  const double hx = 0.5 * map.cellWidth(), hy = 0.5 * map.cellHeight();
  return {{{c.x() - hx, c.y() - hy},
           {c.x() + hx, c.y() - hy},
           {c.x() + hx, c.y() + hy},
           {c.x() - hx, c.y() + hy}}};
}

Polygon randomPolygon(std::mt19937& rng, bool convex, const Vec2& at, double size) {
  const int n = convex ? 3 + static_cast<int>(rng() % 8) : 5 + static_cast<int>(rng() % 12);
  const double start = uniform(rng, 0.0, kTwoPi), squash = uniform(rng, 0.3, 1.0);
  Polygon polygon;
  for (int i = 0; i < n; ++i) {
    const double t = start + kTwoPi * (i + uniform(rng, -0.3, 0.3)) / n;
    const double r = convex ? 1.0 : uniform(rng, 0.25, 1.0);
    polygon.vertices.push_back(
        at + size * rotate(Vec2(r * std::cos(t), squash * r * std::sin(t)), start));
  }
  if (rng() % 2) std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

/// Checks the bitmap after rasterising exactly `polygons`. Cells own their low edges (as in
/// cellIndexOf), so the points sampled in a cell stop just short of its high edges.
void expectConservative(const OccupancyBitmap& map, const std::vector<Polygon>& polygons,
                        const std::string& what) {
  const double diagonal = std::hypot(map.cellWidth(), map.cellHeight());
  const double fractions[] = {0.0, 0.25, 0.5, 0.75, 1.0 - 1e-9};
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      const Polygon cell = cellPolygon(map, i, j);
      double distance = std::numeric_limits<double>::infinity();
      bool holdsPoint = false;
      for (const auto& polygon : polygons) {
        distance = std::min(distance, exact::polygonDistance(cell, polygon));
        if (distance > 0.0) continue;
        for (double a : fractions)
          for (double b : fractions)
            holdsPoint =
                holdsPoint ||
                exact::pointInPolygon(
                    cell.vertices[0] + Vec2(a * map.cellWidth(), b * map.cellHeight()), polygon);
      }
      if (holdsPoint) {
        ASSERT_TRUE(map.blocked(i, j))
            << what << ": cell (" << i << ", " << j << ") holds a point of the polygon";
      }
      if (map.blocked(i, j)) {
        ASSERT_LE(distance, 1e-9) << what << ": cell (" << i << ", " << j
                                  << ") is blocked but does not touch the polygon";
        ASSERT_LE(distance, diagonal) << what;
      }
    }
  }
  // The cell of every point of the polygons' boundaries (vertices and points along the edges).
  for (const auto& polygon : polygons) {
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vec2& a = polygon.vertices[k];
      const Vec2& b = polygon.vertices[(k + 1) % polygon.size()];
      for (int s = 0; s < 50; ++s) {
        const Vec2 p = a + (s / 50.0) * (b - a);
        if (const auto cell = map.cellIndexOf(p)) {
          ASSERT_TRUE(map.blocked(*cell % map.width(), *cell / map.width()))
              << what << ": the cell of boundary point " << p.transpose() << " is free";
        }
      }
    }
  }
}

TEST(OccupancyBitmapTest, CellAddressing) {
  const OccupancyBitmap map({{-2.0, 1.0}, {8.0, 6.0}}, 20, 10);
  EXPECT_EQ(map.width(), 20);
  EXPECT_EQ(map.height(), 10);
  EXPECT_DOUBLE_EQ(map.cellWidth(), 0.5);
  EXPECT_DOUBLE_EQ(map.cellHeight(), 0.5);
  EXPECT_EQ(map.blockedCount(), 0u);
  EXPECT_TRUE(map.cellCenter(0, 0).isApprox(Vec2(-1.75, 1.25)));
  EXPECT_TRUE(map.cellCenter(19, 9).isApprox(Vec2(7.75, 5.75)));
  for (int j = 0; j < map.height(); ++j)
    for (int i = 0; i < map.width(); ++i) {
      const auto index = map.cellIndexOf(map.cellCenter(i, j));
      ASSERT_TRUE(index.has_value());
      EXPECT_EQ(*index, map.index(i, j));
    }
  EXPECT_EQ(map.cellIndexOf({-2.0, 1.0}), map.index(0, 0));  // the near corner
  EXPECT_EQ(map.cellIndexOf({8.0, 6.0}), map.index(19, 9));  // the far corner: last cell
  EXPECT_EQ(map.cellIndexOf({8.0, 3.2}), map.index(19, 4));  // the far edge
  EXPECT_EQ(map.cellIndexOf({-1.5, 1.5}), map.index(1, 1));  // a cell corner: the cell above
  EXPECT_FALSE(map.cellIndexOf({8.0 + 1e-9, 3.0}).has_value());
  EXPECT_FALSE(map.cellIndexOf({0.0, 1.0 - 1e-9}).has_value());
  EXPECT_FALSE(map.cellIndexOf({-5.0, -5.0}).has_value());
  // Far enough out that the cell index overflows an int, and not a number at all.
  EXPECT_FALSE(map.cellIndexOf({1e12, 3.0}).has_value());
  EXPECT_FALSE(map.cellIndexOf({3.0, -1e300}).has_value());
  EXPECT_FALSE(map.cellIndexOf({std::nan(""), 3.0}).has_value());
}

TEST(OccupancyBitmapTest, BlockAndCount) {
  OccupancyBitmap map({{0, 0}, {4, 3}}, 4, 3);
  map.block(2, 1);
  map.block(2, 1);
  map.block(0, 2);
  EXPECT_TRUE(map.blocked(2, 1));
  EXPECT_TRUE(map.blocked(0, 2));
  EXPECT_FALSE(map.blocked(1, 2));
  EXPECT_EQ(map.blockedCount(), 2u);
}

TEST(OccupancyBitmapTest, AlignedRectangleBlocksItsCellsAndTheTouchingOnes) {
  OccupancyBitmap map({{0, 0}, {10, 10}}, 10, 10);
  map.rasterize(Polygon{{{2.25, 3.5}, {5.5, 3.5}, {5.5, 6.75}, {2.25, 6.75}}});
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      // Columns 2..5 and rows 3..6 hold area of the rectangle; nothing else touches it.
      const bool expected = i >= 2 && i <= 5 && j >= 3 && j <= 6;
      EXPECT_EQ(map.blocked(i, j), expected) << i << ", " << j;
    }
  // Cells own their low edges, as in cellIndexOf: an edge lying on a cell boundary blocks the
  // cell that owns the boundary, so [3, 5] x [3, 5] blocks columns and rows 3, 4 and 5.
  OccupancyBitmap aligned({{0, 0}, {10, 10}}, 10, 10);
  aligned.rasterizeConvex(Polygon{{{3, 3}, {5, 3}, {5, 5}, {3, 5}}});
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i)
      EXPECT_EQ(aligned.blocked(i, j), i >= 3 && i <= 5 && j >= 3 && j <= 5) << i << ", " << j;
  for (const Vec2& p : {Vec2(3, 3), Vec2(5, 5), Vec2(5, 3), Vec2(4, 5)})
    EXPECT_TRUE(aligned.blocked(*aligned.cellIndexOf(p) % 10, *aligned.cellIndexOf(p) / 10));
}

TEST(OccupancyBitmapTest, ThinAndTinyPolygonsAreNotLost) {
  OccupancyBitmap map({{0, 0}, {10, 10}}, 10, 10);
  // A sliver far thinner than a cell, diagonal across the map.
  const Polygon sliver{{{0.5, 0.5}, {9.5, 9.49}, {9.5, 9.5}}};
  map.rasterize(sliver);
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(map.blocked(k, k)) << k;
  expectConservative(map, {sliver}, "sliver");
  // A speck inside one cell.
  OccupancyBitmap speck({{0, 0}, {10, 10}}, 10, 10);
  speck.rasterize(Polygon{{{4.4, 7.4}, {4.41, 7.4}, {4.41, 7.41}}});
  EXPECT_EQ(speck.blockedCount(), 1u);
  EXPECT_TRUE(speck.blocked(4, 7));
}

TEST(OccupancyBitmapTest, PolygonsPartlyOrWhollyOutsideAreClipped) {
  OccupancyBitmap map({{0, 0}, {10, 10}}, 20, 20);
  map.rasterize(Polygon{{{20, 20}, {25, 20}, {25, 25}}});
  EXPECT_EQ(map.blockedCount(), 0u);
  const Polygon overhang{{{-3, -3}, {2, -3}, {2, 2}, {-3, 2}}};
  map.rasterize(overhang);
  EXPECT_EQ(map.blockedCount(),
            25u);  // [0, 2]^2: 4 x 4 cells, and the row and column owning x, y = 2
  expectConservative(map, {overhang}, "overhang");
}

TEST(OccupancyBitmapTest, RandomPolygonsAreRasterisedConservatively) {
  std::mt19937 rng(4242);
  for (int k = 0; k < test::budgeted(60, 12); ++k) {
    // Cells of unequal width and height, and an area not at the origin.
    const Aabb2 area{{-3.0, 2.0}, {17.0, 16.0}};
    OccupancyBitmap map(area, 37 + k % 5, 23 + k % 7);
    const bool convex = k % 2 == 0;
    std::vector<Polygon> polygons;
    for (int m = 0; m < 3; ++m) {
      Polygon polygon;
      do {
        polygon =
            randomPolygon(rng, convex, Vec2(uniform(rng, -4.0, 18.0), uniform(rng, 1.0, 17.0)),
                          uniform(rng, 0.1, 4.0));
      } while (exact::polygonDefect(polygon));
      if (convex) {
        map.rasterizeConvex(polygon);
      } else {
        map.rasterize(polygon);
      }
      polygons.push_back(polygon);
    }
    expectConservative(map, polygons, (convex ? "convex " : "non-convex ") + std::to_string(k));
    if (::testing::Test::HasFatalFailure()) return;
    // Random points: one inside a polygon lies in a blocked cell.
    for (int s = 0; s < 2000; ++s) {
      const Vec2 p(uniform(rng, area.min.x(), area.max.x()),
                   uniform(rng, area.min.y(), area.max.y()));
      const bool inside =
          std::any_of(polygons.begin(), polygons.end(),
                      [&p](const Polygon& polygon) { return exact::pointInPolygon(p, polygon); });
      const int cell = *map.cellIndexOf(p);
      if (inside) {
        ASSERT_TRUE(map.blocked(cell % map.width(), cell / map.width())) << p.transpose();
      }
    }
  }
}

// blockNear blocks a cell exactly when its centre lies in the polygon or within the radius of it,
// by Boost.Geometry's point-polygon distance; centres within 1e-9 of the radius may go either way.
// blockNearBorder, likewise, against the distance to the area's sides.
TEST(OccupancyBitmapTest, CentresNearPolygonsAndTheBorderAreBlockedAndNoOthers) {
  std::mt19937 rng(777);
  const Aabb2 area{{-3.0, 2.0}, {17.0, 16.0}};
  for (int k = 0; k < test::budgeted(80, 16); ++k) {
    OccupancyBitmap map(area, 29 + k % 7, 31 + k % 5);
    const bool convex = k % 2 == 0;
    Polygon polygon;
    do {
      polygon = randomPolygon(rng, convex, Vec2(uniform(rng, -4.0, 18.0), uniform(rng, 1.0, 17.0)),
                              uniform(rng, 0.05, 4.0));
    } while (exact::polygonDefect(polygon));
    const double radius = k % 8 == 3 ? 0.0 : uniform(rng, 0.0, 2.5);
    const double border = uniform(rng, -0.5, 2.0);
    map.blockNear(polygon, radius);
    map.blockNearBorder(border);
    for (int j = 0; j < map.height(); ++j)
      for (int i = 0; i < map.width(); ++i) {
        const Vec2 c = map.cellCenter(i, j);
        const Polygon point{{c, c, c}};
        const double d =
            exact::pointInPolygon(c, polygon) ? 0.0 : exact::polygonDistance(point, polygon);
        const double toSide = std::min({c.x() - area.min.x(), area.max.x() - c.x(),
                                        c.y() - area.min.y(), area.max.y() - c.y()});
        const bool near = d <= radius + 1e-9 || toSide <= border + 1e-9;
        const bool far = d > radius - 1e-9 && toSide > border - 1e-9;
        if (near && far) continue;  // on a boundary: either answer
        ASSERT_EQ(map.blocked(i, j), near)
            << "case " << k << (convex ? " convex" : " non-convex") << ", cell " << i << ", " << j
            << ": distance " << d << " radius " << radius << ", to the border " << toSide
            << " border " << border;
      }
  }
}

// Polygons far outside the area (a scene may place one anywhere) block nothing, at once: no cell
// index past what an int holds, no scan of rows that do not exist.
TEST(OccupancyBitmapTest, PolygonsFarOutsideTheAreaBlockNothing) {
  OccupancyBitmap map({{0.0, 0.0}, {10.0, 10.0}}, 128, 128);
  auto square = [](double x, double y) {
    return Polygon{{{x, y}, {x + 1.0, y}, {x + 1.0, y + 1.0}, {x, y + 1.0}}};
  };
  for (const Polygon& far : {square(1e9, 5.0), square(-1e9, 5.0), square(5.0, 1e9),
                             square(5.0, -1e9), square(3e8, 3e8)}) {
    map.blockNear(far, 0.5);
    map.rasterize(far);
  }
  map.blockNearBorder(-std::numeric_limits<double>::infinity());
  map.blockNearBorder(-1e9);
  EXPECT_EQ(map.blockedCount(), 0u);
  map.blockNearBorder(std::numeric_limits<double>::infinity());
  EXPECT_EQ(map.blockedCount(), 128u * 128u);
}

}  // namespace
}  // namespace mamp
