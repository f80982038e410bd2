#include "import/robot_outline.h"

#include <algorithm>
#include <cmath>
#include <optional>

// The same Boost.Geometry configuration as core/src/exact_geometry.cpp.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "mamp/core/collinear_vertices.h"
#include "mamp/core/convex_decomposition.h"
#include "mamp/core/scene_writer.h"

namespace mamp::import {

namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false, /*closed=*/true>;
using BgMultiPoint = bg::model::multi_point<BgPoint>;

BgPolygon toBoost(const Polygon& polygon) {
  BgPolygon out;
  for (const auto& p : polygon.vertices) out.outer().emplace_back(p.x(), p.y());
  if (!polygon.vertices.empty())
    out.outer().emplace_back(polygon.vertices.front().x(), polygon.vertices.front().y());
  bg::correct(out);
  return out;
}

double extentOf(const Aabb2& box) {
  return std::max(box.width(), box.height());
}

/// A point strictly inside the polygon near its centroid (see robotOutline).
Vec2 graspPoint(const Polygon& polygon) {
  const BgPolygon boost = toBoost(polygon);
  const auto inside = [&](const Vec2& p) { return bg::within(BgPoint(p.x(), p.y()), boost); };
  const Vec2 c = centroid(polygon);
  if (inside(c)) return c;
  std::optional<Vec2> best;
  const auto consider = [&](const Vec2& candidate) {
    if (inside(candidate) && (!best || (candidate - c).norm() < (*best - c).norm()))
      best = candidate;
  };
  const std::size_t n = polygon.size();
  for (int axis = 0; axis < 2; ++axis) {
    const int other = 1 - axis;
    std::vector<double> crossings;  // along `axis`, of the line through c parallel to `axis`
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = polygon.vertices[i];
      const Vec2& b = polygon.vertices[(i + 1) % n];
      if ((a[other] > c[other]) == (b[other] > c[other])) continue;
      const double t = (c[other] - a[other]) / (b[other] - a[other]);
      crossings.push_back(a[axis] + t * (b[axis] - a[axis]));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
      Vec2 mid = c;
      mid[axis] = 0.5 * (crossings[i] + crossings[i + 1]);
      consider(mid);
    }
  }
  if (best) return *best;
  // Otherwise the centroid of the polygon's largest triangle, which is inside it.
  Vec2 fallback = polygon.vertices.front();
  double largest = 0.0;
  for (const auto& triangle : triangulate(polygon)) {
    const double area = std::abs(signedArea(triangle));
    if (area > largest) {
      largest = area;
      fallback = centroid(triangle);
    }
  }
  return fallback;
}

}  // namespace

RobotOutline robotOutline(const MeshFootprint& footprint, const std::string& meshName) {
  RobotOutline robot;
  std::size_t holes = 0;
  for (const auto& part : footprint.parts) holes += part.holes.size();
  if (footprint.parts.size() == 1) {
    robot.polygon = footprint.parts.front().outer;
    if (holes > 0)
      robot.warnings.push_back("the robot's footprint (" + meshName + ") has " +
                               std::to_string(holes) +
                               " hole(s); the robot is its outer outline with the holes filled");
  } else {
    BgMultiPoint points;
    for (const auto& part : footprint.parts)
      for (const auto& v : part.outer.vertices) points.push_back(BgPoint(v.x(), v.y()));
    BgPolygon hull;
    bg::convex_hull(points, hull);
    for (const auto& p : hull.outer()) robot.polygon.vertices.emplace_back(p.x(), p.y());
    if (robot.polygon.size() > 1 && robot.polygon.vertices.front() == robot.polygon.vertices.back())
      robot.polygon.vertices.pop_back();
    robot.polygon.vertices =
        dropCollinearVertices(robot.polygon.vertices, 1e-6 * extentOf(footprint.bounds));
    robot.warnings.push_back("the robot's footprint (" + meshName + ") has " +
                             std::to_string(footprint.parts.size()) +
                             " separate parts; the robot is their convex hull (area " +
                             formatNumber(std::abs(signedArea(robot.polygon))) + " instead of " +
                             formatNumber(footprint.area()) + ")");
  }
  robot.polygon = counterClockwise(std::move(robot.polygon));
  return robot;
}

Vec2 robotGrasp(const Polygon& polygon) {
  // On the robot's grid when that keeps it inside (short numbers in the file).
  const Vec2 grasp = graspPoint(polygon);
  const Vec2 snapped = DecimalGrid::forExtent(extentOf(boundingBox(polygon))).snap(grasp);
  return bg::within(BgPoint(snapped.x(), snapped.y()), toBoost(polygon)) ? snapped : grasp;
}

}  // namespace mamp::import
