// The slab-sweep union (core/region_union.h), the decimal grid it snaps to and the collinear
// vertex removal, on shapes whose union is known: overlapping and touching rectangles (areas by
// coordinate compression, independent of the sweep), a frame with a hole, the slivers a tilted
// extrusion projects to, and seeded random triangle soups checked point by point against the
// triangles themselves.
#include "mamp/core/region_union.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mamp/core/collinear_vertices.h"
#include "mamp/core/exact_geometry.h"
#include "support/test_budget.h"

namespace mamp {
namespace {

constexpr double kTight = 1e-9;

std::vector<Triangle2> rectangleTriangles(double x0, double y0, double x1, double y1) {
  return {Triangle2{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1)},
          Triangle2{Vec2(x0, y0), Vec2(x1, y1), Vec2(x0, y1)}};
}

void append(std::vector<Triangle2>& to, const std::vector<Triangle2>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

/// Area of a union of axis-aligned rectangles, by coordinate compression.
double rectangleUnionArea(const std::vector<std::array<double, 4>>& boxes) {
  std::vector<double> xs, ys;
  for (const auto& b : boxes) {
    xs.insert(xs.end(), {b[0], b[2]});
    ys.insert(ys.end(), {b[1], b[3]});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      for (const auto& b : boxes)
        if (cx > b[0] && cx < b[2] && cy > b[1] && cy < b[3]) {
          total += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
          break;
        }
    }
  return total;
}

double totalArea(const std::vector<PolygonWithHoles>& parts) {
  double total = 0.0;
  for (const auto& part : parts) total += part.area();
  return total;
}

bool inPart(const PolygonWithHoles& part, const Vec2& p) {
  if (!containsPoint(part.outer, p)) return false;
  for (const auto& hole : part.holes)
    if (containsPoint(hole, p)) return false;
  return true;
}

TEST(DecimalGrid, StepIsTheLargestPowerOfTenWithinAMillionthOfTheExtent) {
  EXPECT_EQ(DecimalGrid::forExtent(110.0).exponent(), -4);  // 1.1e-4 -> 1e-4
  EXPECT_EQ(DecimalGrid::forExtent(5.0).exponent(), -6);
  EXPECT_EQ(DecimalGrid::forExtent(1e6).exponent(), 0);
  EXPECT_EQ(DecimalGrid::forExtent(0.0).exponent(), -22);  // clamped where 10^k stays exact
  const DecimalGrid grid(-4);
  EXPECT_EQ(grid.snap(2.0099999), 2.01);  // the double nearest the decimal: prints short
  EXPECT_EQ(grid.snap(-36.98004), -36.98);
  EXPECT_EQ(grid.index(-36.98), -369800);
  EXPECT_EQ(grid.value(grid.index(55.0101)), 55.0101);
  EXPECT_EQ(DecimalGrid(2).snap(151.0), 200.0);
}

TEST(CollinearVertices, DropsCollinearAndRepeatedButKeepsTriangles) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {2, 2}, {0, 2}, {0, 1.0000001}};
  const auto kept = dropCollinearVertices(square, 1e-6);
  ASSERT_EQ(kept.size(), 4u);
  EXPECT_NEAR(std::abs(signedArea(Polygon{kept})), 4.0, kTight);
  const std::vector<Vec2> thin{{0, 0}, {1, 1e-9}, {2, 0}};
  EXPECT_EQ(dropCollinearVertices(thin, 1e-6).size(), 3u);
}

TEST(RegionUnion, OverlappingAndTouchingRectanglesMergeIntoOnePartWithItsHole) {
  // A frame of four overlapping bars around the hole [1,5]x[1,5], and a bar touching it.
  const std::vector<std::array<double, 4>> bars{
      {0, 0, 6, 1}, {0, 0, 1, 6}, {0, 5, 6, 6}, {5, 0.5, 6, 6}, {6, 2, 8, 3}};
  std::vector<Triangle2> triangles;
  for (const auto& b : bars) append(triangles, rectangleTriangles(b[0], b[1], b[2], b[3]));
  const auto parts = unionOfTriangles(triangles, DecimalGrid::forExtent(8.0));
  ASSERT_EQ(parts.size(), 1u);
  ASSERT_EQ(parts[0].holes.size(), 1u);
  EXPECT_NEAR(parts[0].area(), rectangleUnionArea(bars), kTight);
  EXPECT_NEAR(std::abs(signedArea(parts[0].holes[0])), 16.0, kTight);
  EXPECT_GT(signedArea(parts[0].outer), 0.0);     // counter-clockwise
  EXPECT_LT(signedArea(parts[0].holes[0]), 0.0);  // clockwise
  EXPECT_FALSE(exact::polygonDefect(parts[0].outer));
  EXPECT_TRUE(inPart(parts[0], {7.0, 2.5}));
  EXPECT_FALSE(inPart(parts[0], {3.0, 3.0}));
}

TEST(RegionUnion, TiltedExtrusionSliversAreAbsorbed) {
  // The BugTrap case, on a C of four bars: each face's top copy is shifted by 0.021 in y, and its
  // walls project to thin slivers overlapping both copies. A convex face swept up by `shift` gains
  // shift * width.
  const double shift = 0.021;
  const std::vector<std::array<double, 4>> bars{
      {0, 0, 6, 1}, {0, 0, 1, 6}, {0, 5, 6, 6}, {5, 3.5, 6, 6}};
  std::vector<Triangle2> triangles;
  std::vector<std::array<double, 4>> grown;
  for (const auto& b : bars) {
    append(triangles, rectangleTriangles(b[0], b[1], b[2], b[3]));
    append(triangles, rectangleTriangles(b[0], b[1] + shift, b[2], b[3] + shift));
    // The walls: for each edge, the quad between the edge and its shifted copy.
    const std::array<Vec2, 4> c{Vec2(b[0], b[1]), Vec2(b[2], b[1]), Vec2(b[2], b[3]),
                                Vec2(b[0], b[3])};
    for (int i = 0; i < 4; ++i) {
      const Vec2 a = c[i], d = c[(i + 1) % 4], up(0, shift);
      triangles.push_back({a, d, d + up});
      triangles.push_back({a, d + up, a + up});
    }
    grown.push_back({b[0], b[1], b[2], b[3] + shift});
  }
  const auto parts = unionOfTriangles(triangles, DecimalGrid::forExtent(6.0));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_TRUE(parts[0].holes.empty());  // a C: open between y = 1 and y = 3.5 on the right
  EXPECT_NEAR(totalArea(parts), rectangleUnionArea(grown), 1e-9);
}

TEST(RegionUnion, RandomTriangleSoupsMatchTheTrianglesPointByPoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0);
  for (int soup = 0; soup < test::budgeted(20, 4); ++soup) {
    SCOPED_TRACE(soup);
    std::vector<Triangle2> triangles;
    for (int t = 0; t < 12; ++t) {
      const Vec2 a(coordinate(rng), coordinate(rng));
      triangles.push_back({a, a + Vec2(coordinate(rng) * 0.3, coordinate(rng) * 0.1),
                           a + Vec2(coordinate(rng) * 0.1 - 0.5, coordinate(rng) * 0.3)});
    }
    const DecimalGrid grid = DecimalGrid::forExtent(15.0);
    for (auto& t : triangles)
      for (auto& v : t) v = grid.snap(v);
    const auto parts = unionOfTriangles(triangles, grid);
    int mismatches = 0, overlaps = 0, checked = 0;
    std::uniform_real_distribution<double> probe(-1.0, 14.0);
    for (int i = 0; i < 4000; ++i) {
      const Vec2 p(probe(rng), probe(rng));
      bool inTriangle = false, nearEdge = false;
      for (const auto& t : triangles) {
        const Polygon tri{{t[0], t[1], t[2]}};
        if (std::abs(signedArea(tri)) < 1e-12) continue;
        inTriangle = inTriangle || containsPoint(tri, p);
        for (int k = 0; k < 3; ++k)
          nearEdge = nearEdge || exact::segmentDistance(p, p, t[k], t[(k + 1) % 3]) < 1e-6;
      }
      if (nearEdge) continue;  // boundary points count either way
      ++checked;
      int inside = 0;
      for (const auto& part : parts) inside += inPart(part, p) ? 1 : 0;
      mismatches += (inside > 0) != inTriangle;
      overlaps += inside > 1;
    }
    EXPECT_GT(checked, 3500);
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(overlaps, 0);
    for (const auto& part : parts) EXPECT_FALSE(exact::polygonDefect(part.outer));
  }
}

TEST(RegionUnion, CutsSplitTheRegionIntoTouchingPieces) {
  // The square [0,4]^2 cut at x = 1 and x = 3: three rectangles that share the cut lines.
  const std::vector<Vec2> square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  std::vector<DirectedEdge> edges;
  for (std::size_t i = 0; i < square.size(); ++i)
    edges.push_back({square[i], square[(i + 1) % square.size()]});
  const auto rings = regionRings(edges, {1.0, 3.0}, DecimalGrid::forExtent(4.0));
  ASSERT_EQ(rings.size(), 3u);
  std::vector<double> areas;
  for (const auto& ring : rings) areas.push_back(signedArea(Polygon{ring}));
  std::sort(areas.begin(), areas.end());
  EXPECT_NEAR(areas[0], 4.0, kTight);
  EXPECT_NEAR(areas[1], 4.0, kTight);
  EXPECT_NEAR(areas[2], 8.0, kTight);
}

}  // namespace
}  // namespace mamp
