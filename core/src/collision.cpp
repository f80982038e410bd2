#include "mamp/core/collision.h"

#include <algorithm>
#include <cmath>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include "mamp/core/convex_decomposition.h"

namespace mamp {

namespace {

// The boundary of every body is extruded into walls spanning the same slab, so two bodies' walls
// meet in 3-D exactly when their outlines cross in the plane.
constexpr double kHalfThickness = 1.0;

using WallModel = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<WallModel> makeWalls(const Polygon& polygon) {
  std::vector<fcl::Vector3d> points;
  std::vector<fcl::Triangle> triangles;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = polygon.vertices[i];
    const Vec2& q = polygon.vertices[(i + 1) % n];
    const std::size_t base = points.size();
    points.emplace_back(p.x(), p.y(), -kHalfThickness);
    points.emplace_back(q.x(), q.y(), -kHalfThickness);
    points.emplace_back(q.x(), q.y(), kHalfThickness);
    points.emplace_back(p.x(), p.y(), kHalfThickness);
    triangles.emplace_back(base, base + 1, base + 2);
    triangles.emplace_back(base, base + 2, base + 3);
  }
  auto model = std::make_shared<WallModel>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

fcl::Transform3d toFcl(const Pose2& pose) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(pose.theta, fcl::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = fcl::Vector3d(pose.x, pose.y, 0.0);
  return tf;
}

const fcl::CollisionRequestd& wallRequest() {
  static const fcl::CollisionRequestd request = [] {
    fcl::CollisionRequestd r;
    r.num_max_contacts = 1;
    r.enable_contact = false;
    return r;
  }();
  return request;
}

double squaredDistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

/// The segments cross at a point inside both (a touch or collinear overlap is left to the
/// distances, which are 0 there).
bool segmentsCross(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const double d0 = cross(a1 - a0, b0 - a0), d1 = cross(a1 - a0, b1 - a0);
  const double d2 = cross(b1 - b0, a0 - b0), d3 = cross(b1 - b0, a1 - b0);
  return ((d0 > 0.0 && d1 < 0.0) || (d0 < 0.0 && d1 > 0.0)) &&
         ((d2 > 0.0 && d3 < 0.0) || (d2 < 0.0 && d3 > 0.0));
}

/// The squared distance between the segments: 0 if they cross, else the smallest of the four
/// end-to-segment distances.
double squaredSegmentsDistance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  if (segmentsCross(a0, a1, b0, b1)) return 0.0;
  return std::min({squaredDistanceToSegment(a0, b0, b1), squaredDistanceToSegment(a1, b0, b1),
                   squaredDistanceToSegment(b0, a0, a1), squaredDistanceToSegment(b1, a0, a1)});
}

}  // namespace

struct CollisionShape::Impl {
  Polygon polygon;
  std::vector<Polygon> pieces;
  std::shared_ptr<WallModel> walls;
  double boundingRadius = 0.0;
};

CollisionShape::CollisionShape(const Polygon& bodyFramePolygon) {
  auto impl = std::make_shared<Impl>();
  impl->polygon = counterClockwise(bodyFramePolygon);
  impl->pieces = convexDecomposition(impl->polygon);
  impl->walls = makeWalls(impl->polygon);
  impl->boundingRadius = mamp::boundingRadius(impl->polygon, Vec2::Zero());
  impl_ = std::move(impl);
}

const Polygon& CollisionShape::polygon() const {
  return impl_->polygon;
}
const std::vector<Polygon>& CollisionShape::convexPieces() const {
  return impl_->pieces;
}
double CollisionShape::boundingRadius() const {
  return impl_->boundingRadius;
}

Aabb2 CollisionShape::bounds(const Pose2& pose) const {
  Aabb2 box;
  for (const auto& p : impl_->polygon.vertices) box.expand(transformPoint(pose, p));
  return box;
}

bool shapesCollide(const CollisionShape& a, const Pose2& poseA, const CollisionShape& b,
                   const Pose2& poseB) {
  const double reach = a.boundingRadius() + b.boundingRadius();
  if ((poseA.position() - poseB.position()).squaredNorm() > reach * reach) return false;
  // Crossing outlines: FCL's exact triangle-triangle tests on the walls, culled by its BVH.
  fcl::CollisionResultd result;
  if (fcl::collide(a.impl().walls.get(), toFcl(poseA), b.impl().walls.get(), toFcl(poseB),
                   wallRequest(), result) > 0)
    return true;
  // Outlines that do not cross are either apart or nested: one vertex of each settles it.
  const Vec2 aVertex = transformPoint(poseA, a.polygon().vertices.front());
  const Vec2 bVertex = transformPoint(poseB, b.polygon().vertices.front());
  return containsPoint(b.polygon(), inverseTransformPoint(poseB, aVertex)) ||
         containsPoint(a.polygon(), inverseTransformPoint(poseA, bVertex));
}

bool capsulesCollide(const Capsule& a, const Capsule& b) {
  if (!a.bounds().overlaps(b.bounds())) return false;
  // In closed form in the plane: this is the hottest test of arm planning (links against links),
  // and FCL's 3-D capsule distance costs twenty times as much for the same answer.
  const double reach = a.radius + b.radius;
  return squaredSegmentsDistance(a.a, a.b, b.a, b.b) <= reach * reach;
}

double capsuleSeparation(const Capsule& a, const Capsule& b) {
  return std::sqrt(squaredSegmentsDistance(a.a, a.b, b.a, b.b)) - a.radius - b.radius;
}

}  // namespace mamp
