// Splitting polygons with holes into simple pieces (core/hole_splitting.h): the pieces are valid
// simple polygons, interior-disjoint, and cover exactly the polygon, checked against the polygon
// itself at sample points and by area; on hand-made shapes and seeded random squares with holes.
#include "mamp/core/hole_splitting.h"

#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "mamp/core/exact_geometry.h"
#include "support/test_budget.h"

namespace mamp {
namespace {

constexpr double kTight = 1e-9;

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

Polygon clockwise(Polygon polygon) {
  polygon = counterClockwise(std::move(polygon));
  std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

/// Sample points on a grid offset so that none lies on a boundary of the test shapes.
void forSamples(const Aabb2& box, int n, const std::function<void(const Vec2&)>& visit) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      visit({box.min.x() + box.width() * (i + 0.4937) / n,
             box.min.y() + box.height() * (j + 0.5173) / n});
}

void expectExactCover(const PolygonWithHoles& polygon, const std::vector<Polygon>& pieces) {
  double total = 0.0;
  for (const auto& piece : pieces) {
    EXPECT_FALSE(exact::polygonDefect(piece)) << *exact::polygonDefect(piece);
    total += std::abs(signedArea(piece));
  }
  EXPECT_NEAR(total, polygon.area(), kTight * std::max(1.0, polygon.area()));
  const auto inPolygon = [&](const Vec2& p) {
    if (!containsPoint(polygon.outer, p)) return false;
    for (const auto& hole : polygon.holes)
      if (containsPoint(hole, p)) return false;
    return true;
  };
  Aabb2 box = boundingBox(polygon.outer);
  box.min -= Vec2(0.5, 0.5);
  box.max += Vec2(0.5, 0.5);
  int mismatches = 0, overlaps = 0;
  forSamples(box, 150, [&](const Vec2& p) {
    int inside = 0;
    for (const auto& piece : pieces) inside += containsPoint(piece, p) ? 1 : 0;
    mismatches += (inside > 0) != inPolygon(p);
    overlaps += inside > 1;
  });
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(overlaps, 0);
}

TEST(HoleSplitting, PiecesAreSimpleDisjointAndCoverThePolygon) {
  // A square with three holes: two rectangles (one above the other, so one cut crosses both) and
  // an L.
  PolygonWithHoles polygon;
  polygon.outer = rectangle(0, 0, 10, 10);
  polygon.holes = {clockwise(rectangle(1, 1, 3, 3)), clockwise(rectangle(1.5, 5, 2.5, 9)),
                   clockwise(Polygon{{{5, 2}, {5, 8}, {6, 8}, {6, 3}, {8, 3}, {8, 2}}})};
  EXPECT_NEAR(polygon.area(), 100.0 - 4.0 - 4.0 - 8.0, kTight);
  const auto pieces = splitHoles(polygon);
  ASSERT_GE(pieces.size(), 2u);
  expectExactCover(polygon, pieces);
}

TEST(HoleSplitting, PolygonWithoutHolesComesBackWhole) {
  const PolygonWithHoles polygon{rectangle(0, 0, 2, 1), {}};
  const auto pieces = splitHoles(polygon);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_NEAR(std::abs(signedArea(pieces[0])), 2.0, kTight);
}

TEST(HoleSplitting, RandomHolesAreSplitAway) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < test::budgeted(12, 3); ++trial) {
    SCOPED_TRACE(trial);
    // Non-overlapping square holes in cells of a 3x3 grid over [0,30]^2, one in about half the
    // cells, each a random size and place inside its cell.
    PolygonWithHoles polygon{rectangle(0, 0, 30, 30), {}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (unit(rng) < 0.5) continue;
        // On a 0.01 grid, so that the pieces' grid (1e-5) holds the corners exactly.
        const auto round = [](double v) { return std::round(v * 100.0) / 100.0; };
        const double size = round(2.0 + 5.0 * unit(rng));
        const double x = round(10.0 * i + 1.0 + (8.0 - size) * unit(rng));
        const double y = round(10.0 * j + 1.0 + (8.0 - size) * unit(rng));
        polygon.holes.push_back(clockwise(rectangle(x, y, x + size, y + size)));
      }
    const auto pieces = splitHoles(polygon);
    expectExactCover(polygon, pieces);
  }
}

}  // namespace
}  // namespace mamp
