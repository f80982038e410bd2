#include "mamp/core/collision.h"

#include <cmath>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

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

fcl::Transform3d capsuleTransform(const Capsule& c) {
  const Vec2 axis = c.b - c.a;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  // fcl::Capsule lies along its local z axis: turn z onto x, then x onto the segment.
  tf.linear() = (Eigen::AngleAxisd(std::atan2(axis.y(), axis.x()), fcl::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(kPi / 2.0, fcl::Vector3d::UnitY()))
                    .toRotationMatrix();
  const Vec2 mid = 0.5 * (c.a + c.b);
  tf.translation() = fcl::Vector3d(mid.x(), mid.y(), 0.0);
  return tf;
}

const fcl::DistanceRequestd& capsuleDistanceRequest() {
  static const fcl::DistanceRequestd request = [] {
    fcl::DistanceRequestd r;
    r.enable_nearest_points = false;
    r.enable_signed_distance = false;
    // GST_INDEP has a closed form for capsule pairs (segment-segment distance minus the radii).
    r.gjk_solver_type = fcl::GST_INDEP;
    return r;
  }();
  return request;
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
  const fcl::Capsuled shapeA(a.radius, (a.b - a.a).norm());
  const fcl::Capsuled shapeB(b.radius, (b.b - b.a).norm());
  fcl::DistanceResultd result;
  return fcl::distance(&shapeA, capsuleTransform(a), &shapeB, capsuleTransform(b),
                       capsuleDistanceRequest(), result) <= 0.0;
}

}  // namespace mamp
