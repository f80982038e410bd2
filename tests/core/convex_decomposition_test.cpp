// Convex decomposition (Hertel-Mehlhorn) and ear-clipping triangulation: every piece convex and
// counter-clockwise, the pieces tile the polygon exactly (areas add up, pairwise overlap has zero
// area, each piece lies inside the polygon), on hand-made shapes in both orientations and on
// random star-shaped polygons. Overlaps are measured with Boost.Geometry.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "mamp/core/convex_decomposition.h"
#include "mamp/core/exact_geometry.h"

namespace mamp {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, false, true>;
using BgMultiPolygon = bg::model::multi_polygon<BgPolygon>;

BgPolygon toBoost(const Polygon& polygon) {
  BgPolygon out;
  for (const auto& p : polygon.vertices) bg::append(out.outer(), BgPoint(p.x(), p.y()));
  bg::correct(out);
  return out;
}

double overlapArea(const Polygon& a, const Polygon& b) {
  BgMultiPolygon common;
  bg::intersection(toBoost(a), toBoost(b), common);
  return bg::area(common);
}

Polygon reversed(Polygon polygon) {
  std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

int reflexVertexCount(const Polygon& polygon) {
  const Polygon ccw = counterClockwise(polygon);
  const auto& v = ccw.vertices;
  int count = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i)
    if (cross(v[i] - v[(i + n - 1) % n], v[(i + 1) % n] - v[i]) < 0.0) ++count;
  return count;
}

/// Checks that `pieces` tile `polygon`: convex, counter-clockwise, made of the polygon's own
/// vertices, inside it, pairwise overlap-free, and adding up to its area.
void expectTiling(const Polygon& polygon, const std::vector<Polygon>& pieces,
                  const std::string& what) {
  const double area = std::abs(signedArea(polygon));
  const double tolerance = 1e-9 * area;
  ASSERT_FALSE(pieces.empty()) << what;
  double sum = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Polygon& piece = pieces[i];
    ASSERT_GE(piece.size(), 3u) << what;
    EXPECT_TRUE(isConvex(piece)) << what << " piece " << i;
    EXPECT_GT(signedArea(piece), 0.0) << what << " piece " << i << " is not counter-clockwise";
    for (const auto& v : piece.vertices)
      EXPECT_NE(std::find(polygon.vertices.begin(), polygon.vertices.end(), v),
                polygon.vertices.end())
          << what << ": piece " << i << " has a vertex the polygon does not";
    EXPECT_NEAR(overlapArea(piece, polygon), signedArea(piece), tolerance)
        << what << " piece " << i << " leaves the polygon";
    sum += signedArea(piece);
    for (std::size_t j = i + 1; j < pieces.size(); ++j)
      EXPECT_LE(overlapArea(piece, pieces[j]), tolerance)
          << what << " pieces " << i << " and " << j << " overlap";
  }
  EXPECT_NEAR(sum, area, tolerance) << what;
}

const Polygon kEll{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};

TEST(ConvexDecompositionTest, ConvexInputIsOnePiece) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), size(0.2, 5.0);
  for (int k = 0; k < 200; ++k) {
    const int n = 3 + k % 14;
    const double r = size(rng);
    Polygon polygon;
    for (int i = 0; i < n; ++i) {
      const double t = kTwoPi * (i + jitter(rng)) / n;
      polygon.vertices.emplace_back(2.0 * r * std::cos(t) + 7.0,
                                    r * std::sin(t) - 3.0);  // an ellipse
    }
    if (k % 2) polygon = reversed(polygon);
    const auto pieces = convexDecomposition(polygon);
    ASSERT_EQ(pieces.size(), 1u) << k;
    expectTiling(polygon, pieces, "convex " + std::to_string(k));
    EXPECT_EQ(pieces[0].size(), polygon.size());
  }
}

TEST(ConvexDecompositionTest, EllShapeIsTwoPiecesInBothOrientations) {
  for (const Polygon& ell : {kEll, reversed(kEll)}) {
    const auto pieces = convexDecomposition(ell);
    EXPECT_EQ(pieces.size(), 2u);
    expectTiling(ell, pieces, "L");
  }
}

TEST(ConvexDecompositionTest, HandMadeNonConvexShapes) {
  // A comb with three teeth, a U, a cross, a zig-zag band and koga1992's OBJ_3 (a notched block).
  const std::vector<Polygon> shapes = {
      {{{0, 0},
        {5, 0},
        {5, 3},
        {4, 3},
        {4, 1},
        {3, 1},
        {3, 3},
        {2, 3},
        {2, 1},
        {1, 1},
        {1, 3},
        {0, 3}}},
      {{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}},
      {{{1, 0},
        {2, 0},
        {2, 1},
        {3, 1},
        {3, 2},
        {2, 2},
        {2, 3},
        {1, 3},
        {1, 2},
        {0, 2},
        {0, 1},
        {1, 1}}},
      {{{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}, {4, 1.5}, {3, 2.5}, {2, 1.5}, {1, 2.5}, {0, 1.5}}},
      {{{-0.8, -0.75},
        {0.8, -0.75},
        {0.8, 0.75},
        {0.2, 0.75},
        {0.2, 0.35},
        {-0.2, 0.35},
        {-0.2, 0.75},
        {-0.8, 0.75}}},
  };
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    for (const Polygon& shape : {shapes[k], reversed(shapes[k])}) {
      ASSERT_FALSE(exact::polygonDefect(shape)) << k;
      const auto pieces = convexDecomposition(shape);
      expectTiling(shape, pieces, "shape " + std::to_string(k));
      EXPECT_GE(pieces.size(), 2u) << k;
      // Hertel-Mehlhorn keeps only essential diagonals, at most two per reflex vertex.
      EXPECT_LE(static_cast<int>(pieces.size()), 2 * reflexVertexCount(shape) + 1) << k;
    }
  }
}

TEST(ConvexDecompositionTest, CollinearVerticesAreHarmless) {
  // A square with extra vertices along its edges is still one convex piece.
  const Polygon dense{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};
  const auto pieces = convexDecomposition(dense);
  ASSERT_EQ(pieces.size(), 1u);
  expectTiling(dense, pieces, "dense square");
  // An L with a vertex in the middle of its long edge.
  const Polygon ell{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}, {0, 1.5}}};
  expectTiling(ell, convexDecomposition(ell), "dense L");
  const auto triangles = triangulate(dense);
  EXPECT_EQ(triangles.size(), 2u);  // collinear vertices are dropped first: 4 corners
  expectTiling(dense, triangles, "dense square triangles");
}

Polygon randomStar(std::mt19937& rng, int n, double size) {
  std::uniform_real_distribution<double> jitter(-0.4, 0.4), radius(0.15, 1.0);
  Polygon polygon;
  const double start = std::uniform_real_distribution<double>(0.0, kTwoPi)(rng);
  for (int i = 0; i < n; ++i) {
    const double t = start + kTwoPi * (i + jitter(rng)) / n;
    polygon.vertices.push_back(size * radius(rng) * Vec2(std::cos(t), std::sin(t)));
  }
  return polygon;
}

TEST(ConvexDecompositionTest, RandomStarPolygonsDecomposeCorrectly) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> size(0.2, 5.0);
  int nonConvex = 0, tested = 0;
  std::size_t maxPieces = 0;
  while (tested < 1000) {
    const int n = 4 + static_cast<int>(rng() % 21);
    Polygon star = randomStar(rng, n, size(rng));
    if (exact::polygonDefect(star)) continue;
    if (tested % 2) star = reversed(star);
    ++tested;
    const auto pieces = convexDecomposition(star);
    expectTiling(star, pieces, "star " + std::to_string(tested));
    const int reflex = reflexVertexCount(star);
    EXPECT_LE(static_cast<int>(pieces.size()), 2 * reflex + 1) << tested;
    if (reflex > 0) {
      ++nonConvex;
      EXPECT_GE(pieces.size(), 2u) << tested;
    } else {
      EXPECT_EQ(pieces.size(), 1u) << tested;
    }
    maxPieces = std::max(maxPieces, pieces.size());
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GE(nonConvex, 900);
  EXPECT_GE(maxPieces, 5u);
}

TEST(TriangulateTest, GivesNMinusTwoCounterClockwiseTriangles) {
  for (const Polygon& ell : {kEll, reversed(kEll)}) {
    const auto triangles = triangulate(ell);
    EXPECT_EQ(triangles.size(), ell.size() - 2);
    for (const auto& t : triangles) EXPECT_EQ(t.size(), 3u);
    expectTiling(ell, triangles, "L triangles");
  }
  std::mt19937 rng(7);
  int tested = 0;
  while (tested < 300) {
    const int n = 3 + static_cast<int>(rng() % 28);
    Polygon star = randomStar(rng, n, 1.0 + tested % 4);
    if (exact::polygonDefect(star)) continue;
    if (tested % 2) star = reversed(star);
    ++tested;
    const auto triangles = triangulate(star);
    ASSERT_EQ(triangles.size(), star.size() - 2) << tested;
    for (const auto& t : triangles) ASSERT_EQ(t.size(), 3u);
    expectTiling(star, triangles, "star triangles " + std::to_string(tested));
    if (::testing::Test::HasFailure()) break;
  }
}

}  // namespace
}  // namespace mamp
