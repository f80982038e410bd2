// Property test of the collision adapter (collision.h), and of the validator's separating-axis
// filter (convex_geometry.h), against the exact Boost.Geometry predicates.
//
// FCL 0.7's GJK is unreliable on these planar queries: with the default libccd solver it reports
// Convex-vs-Convex contacts for shapes up to ~0.05 apart, and its own GJK (GST_INDEP) reports
// contacts up to 1e-6 apart and, rarely, misses real penetrations (see the regression case
// below). This test draws random convex and non-convex (star-shaped) polygons of sizes 0.2..5 and
// random capsules, places them at random poses with most samples near contact (gaps in [0, 0.1],
// exact touching, shallow penetration, face-to-face approaches), and requires the adapter to
// agree with the exact geometry whenever the pair is apart or overlapping by more than a
// tolerance band of kBandPerUnit * scale; pairs inside the band may go either way, and how many
// there were is recorded (RecordProperty, and printed).
#define BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "mamp/core/collision.h"
#include "mamp/core/convex_geometry.h"
#include "mamp/core/exact_geometry.h"
#include "support/test_budget.h"

namespace mamp {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, false, true>;
using BgMultiPolygon = bg::model::multi_polygon<BgPolygon>;

// Pairs closer to contact than this (times the larger body's size, at least 1) may be reported
// either way. The adapter is meant to be exact up to rounding, so the band is tight; a GJK-based
// test would need at least 1e-6 (FCL's GJK stops at that distance from the Minkowski origin).
constexpr double kBandPerUnit = 1e-9;

double bandFor(double scale) {
  return kBandPerUnit * std::max(1.0, scale);
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

double logUniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}

int uniformInt(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

/// A random test body: its polygon (body frame), a point known to lie inside it, and its size.
struct Body {
  Polygon polygon;
  Vec2 inside;
  double size = 0.0;  // bounding radius about the body origin
  bool convex = false;
};

/// Random angles around the circle, sorted, no two closer than `minGap`, no gap of pi or more.
std::vector<double> spreadAngles(std::mt19937& rng, int n, double jitter) {
  std::vector<double> angles(n);
  const double start = uniform(rng, 0.0, kTwoPi);
  for (int i = 0; i < n; ++i) angles[i] = start + kTwoPi * (i + uniform(rng, -jitter, jitter)) / n;
  return angles;
}

/// A convex polygon inscribed in a random ellipse, its origin off-centre.
Body randomConvex(std::mt19937& rng, double size) {
  const int n = uniformInt(rng, 3, 10);
  const std::vector<double> angles = spreadAngles(rng, n, 0.3);
  const double a = 1.0, b = uniform(rng, 0.3, 1.0), turn = uniform(rng, 0.0, kTwoPi);
  const Vec2 offset(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3));
  Polygon polygon;
  for (double t : angles)
    polygon.vertices.push_back(offset + rotate({a * std::cos(t), b * std::sin(t)}, turn));
  const double radius = boundingRadius(polygon, Vec2::Zero());
  for (auto& v : polygon.vertices) v *= size / radius;
  if (uniformInt(rng, 0, 1) == 1) std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return {polygon, centroid(polygon), size, true};
}

/// A star-shaped polygon about its origin with random radii: simple, usually non-convex.
Body randomStar(std::mt19937& rng, double size) {
  const int n = uniformInt(rng, 5, 16);
  const std::vector<double> angles = spreadAngles(rng, n, 0.35);
  Polygon polygon;
  for (double t : angles)
    polygon.vertices.push_back(uniform(rng, 0.3, 1.0) * Vec2(std::cos(t), std::sin(t)));
  const double radius = boundingRadius(polygon, Vec2::Zero());
  for (auto& v : polygon.vertices) v *= size / radius;
  if (uniformInt(rng, 0, 1) == 1) std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return {polygon, Vec2::Zero(), size, isConvex(polygon)};
}

Body randomBody(std::mt19937& rng) {
  const double size = logUniform(rng, 0.2, 5.0);
  for (;;) {
    Body body = uniformInt(rng, 0, 1) == 0 ? randomConvex(rng, size) : randomStar(rng, size);
    if (!exact::polygonDefect(body.polygon)) return body;
  }
}

/// The body shrunk by `depth` (Boost.Geometry buffer with a negative distance), as world polygons.
std::vector<Polygon> eroded(const Polygon& worldPolygon, double depth) {
  BgPolygon in;
  for (const auto& p : worldPolygon.vertices) bg::append(in.outer(), BgPoint(p.x(), p.y()));
  bg::correct(in);
  BgMultiPolygon out;
  bg::buffer(in, out, bg::strategy::buffer::distance_symmetric<double>(-depth),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(),
             bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_circle(8));
  std::vector<Polygon> pieces;
  for (const auto& piece : out) {
    Polygon polygon;
    const auto& ring = piece.outer();
    for (std::size_t i = 0; i + 1 < ring.size(); ++i)
      polygon.vertices.emplace_back(ring[i].x(), ring[i].y());
    if (polygon.size() >= 3) pieces.push_back(polygon);
  }
  return pieces;
}

/// True when the two world polygons share a disk of radius `depth`: they overlap by more than the
/// band, whatever the direction of approach.
bool overlapBeyond(const Polygon& a, const Polygon& b, double depth) {
  for (const auto& pa : eroded(a, depth))
    for (const auto& pb : eroded(b, depth))
      if (exact::polygonsIntersect(pa, pb)) return true;
  return false;
}

/// The parameter where `farEnough` flips from false (at lo) to true (at hi), by bisection; the
/// returned end satisfies it.
template <typename Predicate>
double bisect(double lo, double hi, Predicate farEnough) {
  for (int i = 0; i < 44 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (farEnough(mid) ? hi : lo) = mid;
  }
  return hi;
}

struct Tally {
  int samples = 0;
  int apart = 0;        // exact distance beyond the band
  int overlapping = 0;  // overlap beyond the band
  int nearContact = 0;  // inside the band: either answer is accepted
  int withinTenth = 0;  // exact distance in [0, 0.1]: the regime where libccd fails
  int falsePositives = 0;
  int falseNegatives = 0;
  std::vector<std::string> examples;
};

void record(Tally& tally, const char* prefix) {
  const std::string p(prefix);
  ::testing::Test::RecordProperty(p + "_samples", tally.samples);
  ::testing::Test::RecordProperty(p + "_apart", tally.apart);
  ::testing::Test::RecordProperty(p + "_overlapping", tally.overlapping);
  ::testing::Test::RecordProperty(p + "_near_contact", tally.nearContact);
  ::testing::Test::RecordProperty(p + "_within_0_1", tally.withinTenth);
  ::testing::Test::RecordProperty(p + "_false_positives", tally.falsePositives);
  ::testing::Test::RecordProperty(p + "_false_negatives", tally.falseNegatives);
  std::printf(
      "[ %s ] samples %d: apart %d, overlapping %d, near contact (band) %d, gap in [0,0.1] %d; "
      "false positives %d, false negatives %d\n",
      prefix, tally.samples, tally.apart, tally.overlapping, tally.nearContact, tally.withinTenth,
      tally.falsePositives, tally.falseNegatives);
  for (const auto& e : tally.examples) std::printf("  %s\n", e.c_str());
}

std::string describePair(const Body& a, const Pose2& pa, const Body& b, const Pose2& pb,
                         double distance) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer,
                "sizes %.3g/%.3g (%s/%s), poses (%.6g %.6g %.6g) (%.6g %.6g %.6g), distance %.3g",
                a.size, b.size, a.convex ? "convex" : "star", b.convex ? "convex" : "star", pa.x,
                pa.y, pa.theta, pb.x, pb.y, pb.theta, distance);
  return buffer;
}

TEST(CollisionPropertyTest, PolygonPairsAgreeWithExactGeometryOutsideTheBand) {
  std::mt19937 rng(20240611);
  const int kSamples = test::budgeted(12000);
  Tally tally;
  for (int s = 0; s < kSamples; ++s) {
    const Body a = randomBody(rng);
    const Body b = randomBody(rng);
    const CollisionShape shapeA(a.polygon), shapeB(b.polygon);
    const Pose2 poseA{uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -kPi, kPi)};
    const Polygon worldA = transformed(a.polygon, poseA);
    Pose2 poseB{0.0, 0.0, uniform(rng, -kPi, kPi)};

    const int mode = uniformInt(rng, 0, 9);
    Vec2 direction = rotate(Vec2::UnitX(), uniform(rng, -kPi, kPi));
    if (mode >= 8) {
      // Face to face: an edge of B antiparallel to an edge of A, approaching along its normal.
      const auto& va = worldA.vertices;
      const auto& vb = b.polygon.vertices;
      const double orientA = signedArea(worldA) > 0 ? 1.0 : -1.0;
      const double orientB = signedArea(b.polygon) > 0 ? 1.0 : -1.0;
      const int i = uniformInt(rng, 0, static_cast<int>(va.size()) - 1);
      const int j = uniformInt(rng, 0, static_cast<int>(vb.size()) - 1);
      const Vec2 ea = orientA * (va[(i + 1) % va.size()] - va[i]);
      const Vec2 eb = orientB * (vb[(j + 1) % vb.size()] - vb[j]);
      poseB.theta = wrapAngle(std::atan2(-ea.y(), -ea.x()) - std::atan2(eb.y(), eb.x()));
      direction = Vec2(ea.y(), -ea.x()).normalized();  // outward normal of A's edge
    }
    // B's inside point sits on A's inside point at t = 0, so the bodies overlap there.
    const Vec2 start = transformPoint(poseA, a.inside) - rotate(b.inside, poseB.theta);
    auto placeAt = [&](double t) {
      const Vec2 p = start + t * direction;
      return Pose2{p.x(), p.y(), poseB.theta};
    };
    const double far = 2.0 * (a.size + b.size) + 1.0;
    auto worldBAt = [&](double t) { return transformed(b.polygon, placeAt(t)); };
    if (mode <= 2) {
      poseB = placeAt(uniform(rng, 0.0, 0.75 * far));  // anywhere, mostly overlapping or far
    } else {
      const double touch = bisect(
          0.0, far, [&](double t) { return !exact::polygonsIntersect(worldA, worldBAt(t)); });
      const int kind = uniformInt(rng, 0, 9);
      if (kind <= 3) {  // a gap spread over [0, 0.1]
        const double gap = uniform(rng, 0.0, 0.1);
        poseB = placeAt(bisect(touch, far, [&](double t) {
          return exact::polygonDistance(worldA, worldBAt(t)) >= gap;
        }));
      } else if (kind <= 6) {  // a tiny gap
        const double gap = logUniform(rng, 1e-10, 1e-2);
        poseB = placeAt(bisect(touch, far, [&](double t) {
          return exact::polygonDistance(worldA, worldBAt(t)) >= gap;
        }));
      } else if (kind == 7) {  // touching
        poseB = placeAt(touch);
      } else {  // shallow penetration along the approach
        poseB = placeAt(std::max(0.0, touch - logUniform(rng, 1e-10, 0.1)));
      }
    }

    const Polygon worldB = transformed(b.polygon, poseB);
    const double distance = exact::polygonDistance(worldA, worldB);
    const double band = bandFor(std::max(a.size, b.size));
    // Both argument orders must be right outside the band.
    const bool forward = shapesCollide(shapeA, poseA, shapeB, poseB);
    const bool backward = shapesCollide(shapeB, poseB, shapeA, poseA);
    ++tally.samples;
    if (distance <= 0.1) ++tally.withinTenth;
    if (distance > band) {
      ++tally.apart;
      if (forward || backward) {
        ++tally.falsePositives;
        if (tally.examples.size() < 10)
          tally.examples.push_back("false positive: " + describePair(a, poseA, b, poseB, distance));
      }
    } else if (distance <= 0.0 && overlapBeyond(worldA, worldB, band)) {
      ++tally.overlapping;
      if (!forward || !backward) {
        ++tally.falseNegatives;
        if (tally.examples.size() < 10)
          tally.examples.push_back("false negative: " + describePair(a, poseA, b, poseB, distance));
      }
    } else {
      ++tally.nearContact;
    }
  }
  record(tally, "polygons");
  EXPECT_EQ(tally.falsePositives, 0);
  EXPECT_EQ(tally.falseNegatives, 0);
  // The sampling must actually exercise the regime where libccd goes wrong, and both sides.
  EXPECT_GE(tally.withinTenth, kSamples / 3);
  EXPECT_GE(tally.apart, kSamples / 3);
  EXPECT_GE(tally.overlapping, kSamples / 6);
  EXPECT_LE(tally.nearContact, kSamples / 6);
}

TEST(CollisionPropertyTest, CapsulePairsAgreeWithExactGeometryOutsideTheBand) {
  std::mt19937 rng(77031);
  const int kSamples = test::budgeted(12000);
  Tally tally;
  auto randomCapsule = [&rng](const Vec2& at) {
    const double length = uniformInt(rng, 0, 19) == 0 ? 0.0 : logUniform(rng, 1e-3, 5.0);
    const Vec2 axis = length * rotate(Vec2::UnitX(), uniform(rng, -kPi, kPi));
    return Capsule{at - 0.5 * axis, at + 0.5 * axis, logUniform(rng, 0.02, 1.0)};
  };
  for (int s = 0; s < kSamples; ++s) {
    const Capsule a = randomCapsule(Vec2(uniform(rng, -10, 10), uniform(rng, -10, 10)));
    Capsule b = randomCapsule(Vec2::Zero());
    const int mode = uniformInt(rng, 0, 9);
    if (mode == 8 || mode == 9) {  // parallel, or collinear end to end
      const Vec2 axis = a.b - a.a;
      const double length = (b.b - b.a).norm();
      const Vec2 unit = axis.norm() > 0 ? axis.normalized() : Vec2::UnitX();
      b.a = -0.5 * length * unit;
      b.b = 0.5 * length * unit;
    }
    const Vec2 center = 0.5 * (a.a + a.b);
    Vec2 direction = rotate(Vec2::UnitX(), uniform(rng, -kPi, kPi));
    if (mode == 9) direction = (a.b - a.a).norm() > 0 ? (a.b - a.a).normalized() : direction;
    auto placed = [&](double t) {
      const Vec2 p = center + t * direction;
      return Capsule{b.a + p, b.b + p, b.radius};
    };
    auto segmentGap = [&](const Capsule& c) { return exact::segmentDistance(a.a, a.b, c.a, c.b); };
    const double far = (a.b - a.a).norm() + (b.b - b.a).norm() + a.radius + b.radius + 1.0;
    const double contact = a.radius + b.radius;
    Capsule c;
    if (mode <= 2) {
      c = placed(uniform(rng, 0.0, far));
    } else {
      const double touch =
          bisect(0.0, far, [&](double t) { return segmentGap(placed(t)) >= contact; });
      const int kind = uniformInt(rng, 0, 9);
      double gap = 0.0;
      if (kind <= 3)
        gap = uniform(rng, 0.0, 0.1);
      else if (kind <= 6)
        gap = logUniform(rng, 1e-10, 1e-2);
      else if (kind == 7)
        gap = 0.0;
      else
        gap = -logUniform(rng, 1e-10, 0.1);
      c = gap >= 0
              ? placed(bisect(touch, far,
                              [&](double t) { return segmentGap(placed(t)) >= contact + gap; }))
              : placed(bisect(0.0, touch,
                              [&](double t) { return segmentGap(placed(t)) >= contact + gap; }));
    }

    const double distance = exact::capsuleDistance(a, c);
    const double penetration = contact - segmentGap(c);
    const double scale = std::max({(a.b - a.a).norm() + a.radius, (c.b - c.a).norm() + c.radius});
    const double band = bandFor(scale);
    const bool forward = capsulesCollide(a, c);
    const bool backward = capsulesCollide(c, a);
    ++tally.samples;
    if (distance <= 0.1) ++tally.withinTenth;
    char text[200];
    std::snprintf(
        text, sizeof text,
        "a (%.9g %.9g)-(%.9g %.9g) r %.6g, b (%.9g %.9g)-(%.9g %.9g) r %.6g, distance %.3g",
        a.a.x(), a.a.y(), a.b.x(), a.b.y(), a.radius, c.a.x(), c.a.y(), c.b.x(), c.b.y(), c.radius,
        distance - penetration * (distance <= 0));
    if (distance > band) {
      ++tally.apart;
      if (forward || backward) {
        ++tally.falsePositives;
        if (tally.examples.size() < 10)
          tally.examples.push_back(std::string("false positive: ") + text);
      }
    } else if (penetration > band) {
      ++tally.overlapping;
      if (!forward || !backward) {
        ++tally.falseNegatives;
        if (tally.examples.size() < 10)
          tally.examples.push_back(std::string("false negative: ") + text);
      }
    } else {
      ++tally.nearContact;
    }
  }
  record(tally, "capsules");
  EXPECT_EQ(tally.falsePositives, 0);
  EXPECT_EQ(tally.falseNegatives, 0);
  EXPECT_GE(tally.withinTenth, kSamples / 3);
  EXPECT_GE(tally.apart, kSamples / 3);
  EXPECT_GE(tally.overlapping, kSamples / 6);
  EXPECT_LE(tally.nearContact, kSamples / 6);
}

TEST(CollisionPropertyTest, PolygonFullyInsideAnotherCollides) {
  std::mt19937 rng(5150);
  int contained = 0;
  for (int s = 0; s < 600; ++s) {
    const double bigSize = uniform(rng, 2.0, 5.0);
    const Body big =
        uniformInt(rng, 0, 1) == 0 ? randomConvex(rng, bigSize) : randomStar(rng, bigSize);
    if (exact::polygonDefect(big.polygon)) continue;
    // A point inside the big body (its known inside point, or a random one), and the largest disk
    // about it that the big body contains.
    Vec2 at = big.inside;
    if (s % 2 == 1) {
      const Aabb2 box = boundingBox(big.polygon);
      do {
        at = Vec2(uniform(rng, box.min.x(), box.max.x()), uniform(rng, box.min.y(), box.max.y()));
      } while (!exact::pointInPolygon(at, big.polygon) || boundaryDistance(big.polygon, at) < 0.05);
    }
    const double room = boundaryDistance(big.polygon, at);
    Body small = randomBody(rng);
    const double reach = boundingRadius(small.polygon, small.inside);
    for (auto& v : small.polygon.vertices) v = at + (v - small.inside) * (0.9 * room / reach);
    for (const auto& v : small.polygon.vertices) ASSERT_TRUE(exact::pointInPolygon(v, big.polygon));
    ASSERT_GT(boundaryDistance(big.polygon, small.polygon.vertices[0]), 0.0);
    ++contained;

    const Pose2 pose{uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -kPi, kPi)};
    // The exact reference counts containment as intersection (distance 0) too.
    EXPECT_TRUE(
        exact::polygonsIntersect(transformed(big.polygon, pose), transformed(small.polygon, pose)));
    EXPECT_EQ(
        exact::polygonDistance(transformed(big.polygon, pose), transformed(small.polygon, pose)),
        0.0);
    const CollisionShape shapeBig(big.polygon), shapeSmall(small.polygon);
    EXPECT_TRUE(shapesCollide(shapeBig, pose, shapeSmall, pose)) << "sample " << s;
    EXPECT_TRUE(shapesCollide(shapeSmall, pose, shapeBig, pose)) << "sample " << s;
  }
  EXPECT_GE(contained, 500);
}

TEST(CollisionPropertyTest, TouchingCountsAndAHairlineGapDoesNot) {
  const Polygon unit{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const CollisionShape square(unit);
  // A non-convex neighbour with a corner on the square's corner (1, 1): they meet in that one
  // point; moved down a hair, its edge x = 1 runs along the square's right edge.
  const CollisionShape ell(Polygon{{{1, 1}, {3, 1}, {3, 3}, {-1, 3}, {-1, 1.5}, {1, 1.5}}});
  EXPECT_TRUE(shapesCollide(square, {}, square, {1.0, 0.0, 0.0}));  // shared edge
  EXPECT_TRUE(shapesCollide(square, {}, square, {1.0, 1.0, 0.0}));  // shared corner
  EXPECT_TRUE(shapesCollide(square, {}, square, {0.5, 1.0, 0.0}));  // half an edge
  EXPECT_TRUE(shapesCollide(square, {}, ell, {}));                  // corner to corner
  EXPECT_FALSE(shapesCollide(square, {}, square, {1.0 + 1e-9, 0.0, 0.0}));
  EXPECT_FALSE(shapesCollide(square, {}, square, {1.0 + 1e-9, 1.0 + 1e-9, 0.0}));
  EXPECT_FALSE(shapesCollide(square, {}, ell, {1e-9, 0.0, 0.0}));
  EXPECT_TRUE(shapesCollide(square, {}, ell, {0.0, -1e-9, 0.0}));  // the vertical edges overlap
  // Diamond against the square: its corner 1e-9 off the square's edge, then on it.
  const CollisionShape diamond(Polygon{{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}});
  EXPECT_FALSE(shapesCollide(square, {}, diamond, {2.0 + 1e-9, 0.5, 0.0}));
  EXPECT_TRUE(shapesCollide(square, {}, diamond, {2.0, 0.5, 0.0}));
}

// The validator's separating-axis filter (convex_geometry.h) spares the exact test only for pairs
// it proves apart: on random pairs at and around contact it must never call a pair that shares a
// point separated, and for two convex polygons apart by more than a hair it must find the axis.
TEST(SeparatedByEdgeNormalProperty, NeverSeparatesTouchingPairsAndFindsConvexGaps) {
  std::mt19937 rng(20261217);
  const int kSamples = test::budgeted(6000);
  int touchingOrOverlapping = 0, convexApart = 0, spared = 0;
  for (int s = 0; s < kSamples; ++s) {
    const Body a = randomBody(rng);
    const Body b = randomBody(rng);
    const Pose2 poseA{uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -kPi, kPi)};
    const Polygon worldA = transformed(a.polygon, poseA);
    const double theta = uniform(rng, -kPi, kPi);
    const Vec2 direction = rotate(Vec2::UnitX(), uniform(rng, -kPi, kPi));
    const Vec2 start = transformPoint(poseA, a.inside) - rotate(b.inside, theta);
    auto worldBAt = [&](double t) {
      const Vec2 p = start + t * direction;
      return transformed(b.polygon, Pose2{p.x(), p.y(), theta});
    };
    const double far = 2.0 * (a.size + b.size) + 1.0;
    const double touch =
        bisect(0.0, far, [&](double t) { return !exact::polygonsIntersect(worldA, worldBAt(t)); });
    // At the contact found, a hair inside or outside it, or anywhere from overlap to far apart.
    const int kind = uniformInt(rng, 0, 3);
    const double t = kind == 0   ? touch
                     : kind == 1 ? touch - logUniform(rng, 1e-12, 1e-1)
                     : kind == 2 ? touch + logUniform(rng, 1e-12, 1e-1)
                                 : uniform(rng, 0.0, far);
    const Polygon worldB = worldBAt(t);
    const double margin = bandFor(std::max(a.size, b.size));
    const bool separated = separatedByEdgeNormal(worldA, worldB, margin);
    spared += separated;
    if (exact::polygonsIntersect(worldA, worldB)) {
      ++touchingOrOverlapping;
      EXPECT_FALSE(separated) << "sample " << s << ": a pair that shares a point is called apart";
    } else if (a.convex && b.convex &&
               exact::polygonDistance(worldA, worldB) > 1e-6 * std::max(1.0, a.size + b.size)) {
      ++convexApart;
      EXPECT_TRUE(separated) << "sample " << s << ": convex pair apart, no axis found";
    }
  }
  std::printf("[ separating axis ] samples %d: sharing a point %d, convex apart %d, spared %d\n",
              kSamples, touchingOrOverlapping, convexApart, spared);
  EXPECT_GT(touchingOrOverlapping, kSamples / 10);
  EXPECT_GT(convexApart, kSamples / 20);
}

// Exact contacts far from the origin: a vertex of one triangle at the exact midpoint of an edge
// of the other (integer coordinates, so every input is exact), moved by up to 1e8. The float
// projections round by ulps of 1e8, far above a margin fixed in workspace units; the filter must
// still never call such a pair apart.
TEST(SeparatedByEdgeNormalProperty, NeverSeparatesAnExactContactFarFromTheOrigin) {
  std::mt19937 rng(20261218);
  const int kSamples = test::budgeted(20000);
  int contacts = 0;
  for (int s = 0; s < kSamples; ++s) {
    auto coordinate = [&] { return static_cast<double>(uniformInt(rng, -50, 50)); };
    const Vec2 p(2 * coordinate(), 2 * coordinate()), q(2 * coordinate(), 2 * coordinate());
    if (p == q) continue;
    const Vec2 mid = 0.5 * (p + q);                    // exact: p + q is even
    const Vec2 outward(q.y() - p.y(), p.x() - q.x());  // one side of the edge p q
    const Vec2 apexA = mid - outward * (1 + uniformInt(rng, 0, 3));
    const Vec2 along(q.x() - p.x(), q.y() - p.y());
    const Vec2 b1 = mid + outward * (1 + uniformInt(rng, 0, 3)) + along * uniformInt(rng, -2, 2);
    const Vec2 b2 = b1 + along * (1 + uniformInt(rng, 0, 2));
    const double scale = std::pow(10.0, uniformInt(rng, 0, 8));
    const Vec2 offset(scale * uniformInt(rng, -9, 9), scale * uniformInt(rng, -9, 9));
    const Polygon a{{p + offset, q + offset, apexA + offset}};
    const Polygon b{{mid + offset, b1 + offset, b2 + offset}};
    if (exact::polygonDefect(a) || exact::polygonDefect(b)) continue;
    ASSERT_TRUE(exact::polygonsIntersect(a, b)) << "sample " << s;
    ++contacts;
    EXPECT_FALSE(separatedByEdgeNormal(a, b, bandFor(100.0)))
        << "sample " << s << ": an exact contact at offset " << offset.transpose()
        << " is called apart";
  }
  EXPECT_GT(contacts, kSamples / 2);
}

// A pair found by the property test: FCL 0.7's own GJK (GST_INDEP), on the prisms the adapter
// used to build, reported these as apart although they overlap 0.0188 deep (it stopped when a
// support point it had dropped came back).
TEST(CollisionPropertyTest, RegressionPenetrationMissedByIndependentGjk) {
  const Polygon star{{{0.28008908760942647, -0.17449803149315748},
                      {0.22073591463340708, -0.30885935263643105},
                      {-0.11258706307193489, -0.26576419714777433},
                      {-0.30960189912042207, -0.24883267103282428},
                      {-0.19585291445705799, 0.031288627478752017},
                      {-0.21494528745153391, 0.35088798624081496},
                      {-0.072810237004941228, 0.26530200293096873},
                      {0.24241845796123146, 0.2464368702673268},
                      {0.23129884689313718, -0.0023519447162188315}}};
  const Polygon triangle{{{1.0001456652600991, -0.51529186722486653},
                          {0.43564928126204888, 1.5537391005670482},
                          {-1.3133377537919113, -0.45924893352470542}}};
  const Pose2 poseStar{-7.7022795001596851, -6.119992321980015, -1.2158905626513443};
  const Pose2 poseTriangle{-7.099533261589535, -5.0632025101414033, 2.4395864633449236};
  const Polygon worldStar = transformed(star, poseStar),
                worldTriangle = transformed(triangle, poseTriangle);
  ASSERT_TRUE(overlapBeyond(worldStar, worldTriangle, 0.005));
  const CollisionShape a(star), b(triangle);
  EXPECT_TRUE(shapesCollide(a, poseStar, b, poseTriangle));
  EXPECT_TRUE(shapesCollide(b, poseTriangle, a, poseStar));
}

TEST(CollisionPropertyTest, CapsuleSpecialCases) {
  const Capsule horizontal{{0, 0}, {4, 0}, 0.5};
  // Crossing centre lines.
  EXPECT_TRUE(capsulesCollide(horizontal, {{2, -3}, {2, 3}, 0.01}));
  // Parallel, one above the other: the surfaces 1e-9 apart, then touching, then overlapping.
  EXPECT_FALSE(capsulesCollide(horizontal, {{1, 1.0 + 1e-9}, {3, 1.0 + 1e-9}, 0.5}));
  EXPECT_TRUE(capsulesCollide(horizontal, {{1, 1.0}, {3, 1.0}, 0.5}));
  EXPECT_TRUE(capsulesCollide(horizontal, {{1, 0.9}, {3, 0.9}, 0.5}));
  // Collinear, end to end: the round caps meet at x = 5.
  EXPECT_FALSE(capsulesCollide(horizontal, {{5.5 + 1e-9, 0}, {8, 0}, 1.0}));
  EXPECT_TRUE(capsulesCollide(horizontal, {{5.4, 0}, {8, 0}, 1.0}));
  // Zero-length capsules are disks.
  const Capsule disk{{0, 6}, {0, 6}, 1.0};
  EXPECT_FALSE(capsulesCollide(disk, {{3, 6}, {3, 6}, 1.9}));
  EXPECT_TRUE(capsulesCollide(disk, {{3, 6}, {3, 6}, 2.1}));
  EXPECT_TRUE(capsulesCollide(disk, disk));
  // A disk near the end of a capsule: the cap is round, so the box corner does not count.
  const double diagonal = std::sqrt(0.5) * 1.5;  // both radii 0.75 along the 45-degree line
  EXPECT_FALSE(
      capsulesCollide({{0, 0}, {0, 0}, 0.75}, {{diagonal * 1.01, diagonal * 1.01}, {5, 5}, 0.75}));
  EXPECT_TRUE(
      capsulesCollide({{0, 0}, {0, 0}, 0.75}, {{diagonal * 0.99, diagonal * 0.99}, {5, 5}, 0.75}));
  // One capsule deep inside another.
  EXPECT_TRUE(capsulesCollide(horizontal, {{1.5, 0.1}, {2.5, 0.1}, 0.1}));
}

TEST(CollisionShapeTest, PiecesBoundsAndRadius) {
  const Polygon ell{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};
  const CollisionShape shape(ell);
  EXPECT_NEAR(signedArea(shape.polygon()), 4.0, 1e-12);
  EXPECT_EQ(shape.convexPieces().size(), 2u);
  EXPECT_NEAR(shape.boundingRadius(), std::sqrt(10.0), 1e-12);
  const Pose2 pose{5, -1, kPi / 2};
  const Aabb2 box = shape.bounds(pose);  // (x, y) -> (5 - y, -1 + x)
  EXPECT_NEAR(box.min.x(), 2.0, 1e-12);
  EXPECT_NEAR(box.max.x(), 5.0, 1e-12);
  EXPECT_NEAR(box.min.y(), -1.0, 1e-12);
  EXPECT_NEAR(box.max.y(), 1.0, 1e-12);
  // Clockwise input is the same body.
  Polygon clockwise = ell;
  std::reverse(clockwise.vertices.begin(), clockwise.vertices.end());
  const CollisionShape mirrored(clockwise);
  EXPECT_NEAR(signedArea(mirrored.polygon()), 4.0, 1e-12);
  const CollisionShape probe(Polygon{{{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}}});
  for (const Pose2& p : {Pose2{1.5, 2.0, 0}, Pose2{0.5, 2.5, 0.3}, Pose2{1.5, 0.5, 1.0}}) {
    const bool expected = exact::polygonsIntersect(ell, transformed(probe.polygon(), p));
    EXPECT_EQ(shapesCollide(shape, {}, probe, p), expected);
    EXPECT_EQ(shapesCollide(mirrored, {}, probe, p), expected);
  }
}

}  // namespace
}  // namespace mamp
