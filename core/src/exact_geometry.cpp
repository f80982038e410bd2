#include "mamp/core/exact_geometry.h"

// Boost 1.74's integer rescaling of coordinates is being retired upstream and trips a GCC 12
// false -Wmaybe-uninitialized; the plain floating-point strategies are exact enough here.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
// Boost 1.74's geometry headers include headers it has itself deprecated (a #pragma message).
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

namespace mamp::exact {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false, /*closed=*/true>;
using BgSegment = bg::model::segment<BgPoint>;
using BgBox = bg::model::box<BgPoint>;

BgPolygon toBoost(const Polygon& polygon) {
  BgPolygon out;
  for (const auto& p : polygon.vertices) bg::append(out.outer(), BgPoint(p.x(), p.y()));
  bg::correct(out);  // orientation and closing point
  return out;
}

}  // namespace

std::optional<std::string> polygonDefect(const Polygon& polygon) {
  if (polygon.size() < 3) return "has " + std::to_string(polygon.size()) + " vertices, needs >= 3";
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if ((polygon.vertices[i] - polygon.vertices[(i + 1) % polygon.size()]).norm() < 1e-9)
      return "repeats vertex " + std::to_string((i + 1) % polygon.size()) + " (zero-length edge)";
  }
  const BgPolygon boostPolygon = toBoost(polygon);
  // Crossing edges first: a symmetric bow-tie has zero signed area but is not collinear.
  if (bg::intersects(boostPolygon)) return "is self-intersecting (two of its edges cross)";
  const double area = bg::area(boostPolygon);
  const Aabb2 box = boundingBox(polygon);
  const double scale = std::max(box.width(), box.height());
  if (area <= 1e-9 * scale * scale) return "is degenerate (zero area: its vertices are collinear)";
  bg::validity_failure_type failure;
  if (!bg::is_valid(boostPolygon, failure)) {
    switch (failure) {
      case bg::failure_self_intersections:
        return "is self-intersecting (two of its edges cross)";
      case bg::failure_spikes:
        return "has a spike (an edge folds back onto the previous one)";
      case bg::failure_duplicate_points:
        return "repeats a vertex";
      case bg::failure_few_points:
        return "has too few distinct vertices";
      default:
        return std::string("is not a valid simple polygon (") +
               bg::validity_failure_type_message(failure) + ")";
    }
  }
  return std::nullopt;
}

bool polygonsIntersect(const Polygon& a, const Polygon& b) {
  return bg::intersects(toBoost(a), toBoost(b));
}

double polygonDistance(const Polygon& a, const Polygon& b) {
  return bg::distance(toBoost(a), toBoost(b));
}

bool polygonWithinBox(const Polygon& polygon, const Aabb2& box) {
  // A box is convex: it covers the polygon exactly when it covers the polygon's envelope.
  BgBox envelope;
  bg::envelope(toBoost(polygon), envelope);
  return envelope.min_corner().x() >= box.min.x() && envelope.min_corner().y() >= box.min.y() &&
         envelope.max_corner().x() <= box.max.x() && envelope.max_corner().y() <= box.max.y();
}

bool pointInPolygon(const Vec2& point, const Polygon& polygon) {
  return bg::covered_by(BgPoint(point.x(), point.y()), toBoost(polygon));
}

Polygon offsetPolygon(const Polygon& polygon, double distance) {
  if (distance <= 0.0) return polygon;
  bg::model::multi_polygon<BgPolygon> grown;
  // A mitre limit of 4 keeps sharp corners from growing long spikes (the bevel it then uses
  // still contains the rounded offset, so the result stays a superset).
  bg::buffer(toBoost(polygon), grown, bg::strategy::buffer::distance_symmetric<double>(distance),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(4.0),
             bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
  if (grown.empty()) return polygon;
  const auto largest = std::max_element(
      grown.begin(), grown.end(),
      [](const BgPolygon& a, const BgPolygon& b) { return bg::area(a) < bg::area(b); });
  Polygon out;
  const auto& ring = largest->outer();
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    out.vertices.emplace_back(ring[i].x(), ring[i].y());
  return counterClockwise(out);
}

double segmentDistance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const BgSegment a(BgPoint(a0.x(), a0.y()), BgPoint(a1.x(), a1.y()));
  const BgSegment b(BgPoint(b0.x(), b0.y()), BgPoint(b1.x(), b1.y()));
  return bg::distance(a, b);
}

double capsuleDistance(const Capsule& a, const Capsule& b) {
  return std::max(0.0, segmentDistance(a.a, a.b, b.a, b.b) - a.radius - b.radius);
}

}  // namespace mamp::exact
