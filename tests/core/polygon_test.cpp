// Polygon value functions: area, orientation, centroid, bounds, transforms, convexity and
// point containment (boundary inclusive), checked on hand-computed shapes and, for containment,
// against the Boost.Geometry reference on random points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/polygon.h"

namespace mamp {
namespace {

Polygon reversed(Polygon polygon) {
  std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

const Polygon kUnitSquare{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
// [0,2]x[0,1] and [0,1]x[1,3]: area 4, centroid (2 (1, 0.5) + 2 (0.5, 2)) / 4 = (0.75, 1.25).
const Polygon kEll{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};

TEST(PolygonTest, SignedAreaIsPositiveCounterClockwise) {
  EXPECT_DOUBLE_EQ(signedArea(kUnitSquare), 1.0);
  EXPECT_DOUBLE_EQ(signedArea(reversed(kUnitSquare)), -1.0);
  EXPECT_DOUBLE_EQ(signedArea(Polygon{{{0, 0}, {4, 0}, {0, 3}}}), 6.0);
  EXPECT_DOUBLE_EQ(signedArea(kEll), 4.0);
  EXPECT_DOUBLE_EQ(signedArea(reversed(kEll)), -4.0);
  EXPECT_DOUBLE_EQ(signedArea(Polygon{}), 0.0);
  EXPECT_DOUBLE_EQ(signedArea(Polygon{{{0, 0}, {1, 1}, {2, 2}}}), 0.0);  // collinear
}

TEST(PolygonTest, SignedAreaOfRegularPolygonsAndRigidInvariance) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 3; n <= 40; ++n) {
    const double r = 0.5 + std::abs(u(rng)) * 4.0;
    Polygon polygon;
    for (int i = 0; i < n; ++i)
      polygon.vertices.push_back(r * Vec2(std::cos(kTwoPi * i / n), std::sin(kTwoPi * i / n)));
    const double expected = 0.5 * n * r * r * std::sin(kTwoPi / n);
    EXPECT_NEAR(signedArea(polygon), expected, 1e-12 * expected) << n;
    const Pose2 pose{10 * u(rng), 10 * u(rng), kPi * u(rng)};
    EXPECT_NEAR(signedArea(transformed(polygon, pose)), expected, 1e-11 * expected) << n;
  }
}

TEST(PolygonTest, CounterClockwiseReversesOnlyClockwiseInput) {
  const Polygon ccw = counterClockwise(kEll);
  EXPECT_EQ(ccw.vertices, kEll.vertices);  // already counter-clockwise: untouched
  const Polygon fixed = counterClockwise(reversed(kEll));
  EXPECT_DOUBLE_EQ(signedArea(fixed), 4.0);
  ASSERT_EQ(fixed.size(), kEll.size());
  // Same vertices, same cyclic neighbours.
  for (const auto& v : kEll.vertices)
    EXPECT_NE(std::find(fixed.vertices.begin(), fixed.vertices.end(), v), fixed.vertices.end());
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    const Vec2& a = fixed.vertices[i];
    const Vec2& b = fixed.vertices[(i + 1) % fixed.size()];
    const auto at =
        std::find(kEll.vertices.begin(), kEll.vertices.end(), a) - kEll.vertices.begin();
    EXPECT_EQ(kEll.vertices[(at + 1) % kEll.size()], b);
  }
}

TEST(PolygonTest, CentroidOfKnownShapes) {
  EXPECT_TRUE(centroid(kUnitSquare).isApprox(Vec2(0.5, 0.5), 1e-15));
  EXPECT_TRUE(centroid(kEll).isApprox(Vec2(0.75, 1.25), 1e-15));
  EXPECT_TRUE(centroid(reversed(kEll)).isApprox(Vec2(0.75, 1.25), 1e-15));
  // A triangle's area centroid is its vertex mean.
  const Polygon triangle{{{0, 0}, {6, 0}, {0, 3}}};
  EXPECT_TRUE(centroid(triangle).isApprox(Vec2(2, 1), 1e-15));
  // Extra vertices on the edges shift the vertex mean, not the area centroid.
  const Polygon dense{{{0, 0}, {0.25, 0}, {0.5, 0}, {0.75, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_TRUE(centroid(dense).isApprox(Vec2(0.5, 0.5), 1e-15));
  // Degenerate (collinear) input: the vertex mean.
  EXPECT_TRUE(centroid(Polygon{{{0, 0}, {1, 1}, {5, 5}}}).isApprox(Vec2(2, 2), 1e-15));
  EXPECT_TRUE(centroid(Polygon{}).isApprox(Vec2::Zero()));
}

TEST(PolygonTest, CentroidFollowsRigidMotion) {
  const Pose2 pose{3.0, -2.0, 0.7};
  EXPECT_TRUE(
      centroid(transformed(kEll, pose)).isApprox(transformPoint(pose, Vec2(0.75, 1.25)), 1e-14));
}

TEST(PolygonTest, BoundingBoxTransformAndRadius) {
  const Aabb2 box = boundingBox(kEll);
  EXPECT_EQ(box.min, Vec2(0, 0));
  EXPECT_EQ(box.max, Vec2(2, 3));
  EXPECT_TRUE(boundingBox(Polygon{}).empty());

  const Pose2 quarter{1.0, 2.0, kPi / 2};
  const Polygon moved = transformed(kUnitSquare, quarter);  // (x, y) -> (1 - y, 2 + x)
  ASSERT_EQ(moved.size(), 4u);
  EXPECT_TRUE(moved.vertices[0].isApprox(Vec2(1, 2)));
  EXPECT_TRUE(moved.vertices[1].isApprox(Vec2(1, 3)));
  EXPECT_TRUE(moved.vertices[2].isApprox(Vec2(0, 3)));
  EXPECT_TRUE(moved.vertices[3].isApprox(Vec2(0, 2)));
  for (std::size_t i = 0; i < moved.size(); ++i)
    EXPECT_LT((inverseTransformPoint(quarter, moved.vertices[i]) - kUnitSquare.vertices[i]).norm(),
              1e-15);

  EXPECT_DOUBLE_EQ(boundingRadius(kUnitSquare, Vec2::Zero()), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(boundingRadius(kUnitSquare, Vec2(0.5, 0.5)), std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(boundingRadius(kEll, Vec2::Zero()), std::sqrt(10.0));  // (1, 3)
  EXPECT_DOUBLE_EQ(boundingRadius(Polygon{}, Vec2::Zero()), 0.0);
}

TEST(PolygonTest, IsConvex) {
  EXPECT_TRUE(isConvex(kUnitSquare));
  EXPECT_TRUE(isConvex(reversed(kUnitSquare)));
  EXPECT_TRUE(isConvex(Polygon{{{0, 0}, {4, 0}, {0, 3}}}));
  EXPECT_FALSE(isConvex(kEll));
  EXPECT_FALSE(isConvex(reversed(kEll)));
  // Collinear vertices along an edge do not make the polygon non-convex.
  EXPECT_TRUE(isConvex(Polygon{{{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}}));
  // A dent of 1e-3 does.
  EXPECT_FALSE(isConvex(Polygon{{{0, 0}, {0.5, 1e-3}, {1, 0}, {1, 1}, {0, 1}}}));
  // Fewer than three vertices is not a polygon.
  EXPECT_FALSE(isConvex(Polygon{{{0, 0}, {1, 0}}}));
  // Regular polygons with many vertices stay convex.
  Polygon circle;
  for (int i = 0; i < 200; ++i)
    circle.vertices.emplace_back(std::cos(kTwoPi * i / 200), std::sin(kTwoPi * i / 200));
  EXPECT_TRUE(isConvex(circle));
  EXPECT_TRUE(isConvex(reversed(circle)));
}

TEST(PolygonTest, ContainsPointWithInclusiveBoundary) {
  for (const Polygon& square : {kUnitSquare, reversed(kUnitSquare)}) {
    EXPECT_TRUE(containsPoint(square, {0.5, 0.5}));
    EXPECT_TRUE(containsPoint(square, {0.0, 0.0}));   // vertex
    EXPECT_TRUE(containsPoint(square, {1.0, 1.0}));   // vertex
    EXPECT_TRUE(containsPoint(square, {0.5, 0.0}));   // bottom edge
    EXPECT_TRUE(containsPoint(square, {1.0, 0.25}));  // right edge
    EXPECT_TRUE(containsPoint(square, {0.3, 1.0}));   // top edge
    EXPECT_TRUE(containsPoint(square, {0.0, 0.7}));   // left edge
    EXPECT_FALSE(containsPoint(square, {1.0 + 1e-9, 0.5}));
    EXPECT_FALSE(containsPoint(square, {0.5, -1e-9}));
    EXPECT_FALSE(containsPoint(square, {2.0, 0.0}));  // on the extension of an edge
    EXPECT_FALSE(containsPoint(square, {-1.0, 1.0}));
  }
  for (const Polygon& ell : {kEll, reversed(kEll)}) {
    EXPECT_TRUE(containsPoint(ell, {0.5, 2.5}));
    EXPECT_TRUE(containsPoint(ell, {1.5, 0.5}));
    EXPECT_FALSE(containsPoint(ell, {1.5, 2.0}));  // in the notch
    EXPECT_TRUE(containsPoint(ell, {1.0, 1.0}));   // reflex vertex
    EXPECT_TRUE(containsPoint(ell, {1.0, 2.0}));   // inner edge
    EXPECT_TRUE(containsPoint(ell, {1.5, 1.0}));   // inner edge
    EXPECT_FALSE(containsPoint(ell, {1.0 + 1e-9, 1.0 + 1e-9}));
  }
}

TEST(PolygonTest, ContainsPointAgreesWithBoostOnRandomPoints) {
  // A star-shaped (non-convex) 12-gon, points anywhere around it.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> radius(0.3, 1.0), coordinate(-1.2, 1.2);
  for (int shape = 0; shape < 20; ++shape) {
    Polygon star;
    for (int i = 0; i < 12; ++i)
      star.vertices.push_back(radius(rng) *
                              Vec2(std::cos(kTwoPi * i / 12), std::sin(kTwoPi * i / 12)));
    if (shape % 2) star = reversed(star);
    int inside = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec2 p(coordinate(rng), coordinate(rng));
      const bool expected = exact::pointInPolygon(p, star);
      EXPECT_EQ(containsPoint(star, p), expected) << p.transpose();
      inside += expected;
    }
    EXPECT_GT(inside, 100);
    EXPECT_LT(inside, 1900);
    // Every vertex and every edge midpoint is on the boundary, hence inside.
    for (std::size_t i = 0; i < star.size(); ++i) {
      EXPECT_TRUE(containsPoint(star, star.vertices[i]));
      EXPECT_TRUE(
          containsPoint(star, 0.5 * (star.vertices[i] + star.vertices[(i + 1) % star.size()])));
    }
  }
}

TEST(MathTest, AnglesAndPoses) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(kPi), -kPi, 1e-15);  // [-pi, pi)
  EXPECT_NEAR(wrapAngle(-kPi), -kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(10 * kTwoPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(angleDifference(3.0, -3.0), kTwoPi - 6.0, 1e-15);  // across +-pi, not through 0
  EXPECT_NEAR(angleDifference(-3.0, 3.0), 6.0 - kTwoPi, 1e-15);
  const Pose2 a{0, 0, 3.0}, b{2, 4, -3.0};
  const Pose2 mid = interpolate(a, b, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, 2.0);
  EXPECT_NEAR(std::abs(mid.theta), kPi, 1e-12);
  const Pose2 pose{1, 2, 0.3};
  const Vec2 p(-0.4, 2.5);
  EXPECT_TRUE(inverseTransformPoint(pose, transformPoint(pose, p)).isApprox(p, 1e-15));
  EXPECT_DOUBLE_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
}

}  // namespace
}  // namespace mamp
