// rotationalSymmetryOrder: the half and quarter turns that map a polygon onto itself, on
// hand-made outlines (including one whose vertices are symmetric while the polygon is not) and
// on random star-shaped polygons built with and without the symmetry, checked by containment.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mamp/core/convex_geometry.h"
#include "mamp/core/polygon_symmetry.h"
#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

Polygon rectangle(double halfX, double halfY, const Vec2& at = {0, 0}) {
  return Polygon{{at + Vec2(-halfX, -halfY), at + Vec2(halfX, -halfY), at + Vec2(halfX, halfY),
                  at + Vec2(-halfX, halfY)}};
}

TEST(PolygonSymmetry, RectanglesSquaresAndOffCentreShapes) {
  EXPECT_EQ(rotationalSymmetryOrder(rectangle(2.2, 0.3), 0.0), 2u);
  EXPECT_EQ(rotationalSymmetryOrder(rectangle(0.75, 0.75), 0.0), 4u);
  // A square turned by 45 degrees about the origin, and one listed from another vertex.
  EXPECT_EQ(rotationalSymmetryOrder(Polygon{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}}, 0.0), 4u);
  EXPECT_EQ(rotationalSymmetryOrder(Polygon{{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}}, 0.0), 4u);
  // Off the origin: no symmetry about it.
  EXPECT_EQ(rotationalSymmetryOrder(rectangle(1, 0.5, {0.1, 0}), 0.0), 1u);
  // An S (point-symmetric, not a quarter turn).
  EXPECT_EQ(
      rotationalSymmetryOrder(
          Polygon{{{-2, -1}, {1, -1}, {1, 0}, {2, 0}, {2, 1}, {-1, 1}, {-1, 0}, {-2, 0}}}, 0.0),
      2u);
  // koga1992's objects: two centred rectangles (OBJ_1 a square) and a notched block that is a
  // mirror image of itself, not a turn of itself.
  const Scene koga = loadScene(test::sourcePath("scenes/koga1992.yaml"));
  ASSERT_EQ(koga.objects.size(), 3u);
  EXPECT_EQ(rotationalSymmetryOrder(koga.objects[0].polygon, 0.0), 4u);
  EXPECT_EQ(rotationalSymmetryOrder(koga.objects[1].polygon, 0.0), 2u);
  EXPECT_EQ(rotationalSymmetryOrder(koga.objects[2].polygon, 0.0), 1u);
  EXPECT_EQ(rotationalSymmetryOrder(Polygon{{{0, 0}, {1, 0}}}, 0.0), 1u);  // not a polygon
}

TEST(PolygonSymmetry, SymmetricVerticesAreNotEnoughTheOutlineMustTurnOntoItself) {
  // A rectangle with a notch from its top edge: its six vertices are symmetric under a half
  // turn, the polygon is not (the turned notch opens downwards).
  const Polygon notched{{{-2, -1}, {2, -1}, {2, 1}, {0.5, 0}, {-0.5, 0}, {-2, 1}}};
  EXPECT_EQ(rotationalSymmetryOrder(notched, 0.0), 1u);
  EXPECT_TRUE(containsPoint(notched, {0, -0.5}));
  EXPECT_FALSE(containsPoint(notched, {0, 0.5}));
}

TEST(PolygonSymmetry, ToleranceBoundsHowFarATurnedVertexMayLand) {
  Polygon bar = rectangle(2.2, 0.3);
  bar.vertices[2].x() += 1e-12;
  EXPECT_EQ(rotationalSymmetryOrder(bar, 1e-9), 2u);
  EXPECT_EQ(rotationalSymmetryOrder(bar, 1e-13), 1u);
  EXPECT_EQ(rotationalSymmetryOrder(bar, std::nan("")), 1u);
}

/// A star-shaped polygon about the origin whose radii repeat every `period` of the 4k vertices.
Polygon randomStar(std::mt19937& rng, int k, int period) {
  std::uniform_real_distribution<double> radius(0.5, 2.0);
  std::vector<double> radii;
  for (int i = 0; i < period; ++i) radii.push_back(radius(rng));
  Polygon star;
  const int n = 4 * k;
  for (int i = 0; i < n; ++i) {
    const double r = radii[static_cast<std::size_t>(i % period)];
    // Vertex i is vertex i % k's direction turned by whole quarters (exactly, without
    // trigonometry), so a symmetry built in holds exactly.
    const double a = kTwoPi * (i % k) / n;
    Vec2 p(r * std::cos(a), r * std::sin(a));
    for (int q = 0; q < i / k; ++q) p = Vec2(-p.y(), p.x());
    star.vertices.push_back(p);
  }
  return star;
}

TEST(PolygonSymmetryProperty, TheOrderFoundIsTheOrderBuiltAndContainmentAgrees) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coordinate(-2.5, 2.5);
  for (int round = 0; round < 60; ++round) {
    const int k = 2 + round % 4;  // vertices per quadrant
    // Radii repeating every quadrant (quarter turn), every two (half turn), or not at all.
    const int kind = round % 3;
    const int period = kind == 0 ? k : kind == 1 ? 2 * k : 4 * k;
    const Polygon star = randomStar(rng, k, period);
    const unsigned order = rotationalSymmetryOrder(star, 1e-12);
    const unsigned built = kind == 0 ? 4u : kind == 1 ? 2u : 1u;
    // Random radii could repeat by chance only with probability zero.
    EXPECT_EQ(order, built) << "round " << round;
    for (int sample = 0; sample < 200; ++sample) {
      const Vec2 p(coordinate(rng), coordinate(rng));
      if (order >= 2) {
        EXPECT_EQ(containsPoint(star, p), containsPoint(star, Vec2(-p.x(), -p.y())));
      }
      if (order == 4) {
        EXPECT_EQ(containsPoint(star, p), containsPoint(star, Vec2(-p.y(), p.x())));
      }
    }
  }
}

}  // namespace
}  // namespace mamp
