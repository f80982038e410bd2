#include "mamp/core/collision.h"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>

#include "mamp/core/convex_decomposition.h"

namespace mamp {

namespace {

// Every body is extruded into the same slab, so two prisms meet in 3-D exactly when their
// footprints meet in the plane.
constexpr double kHalfThickness = 1.0;

struct ConvexPiece {
  std::shared_ptr<fcl::Convexd> prism;
  Vec2 center;  // body frame
  double radius = 0.0;
};

std::shared_ptr<fcl::Convexd> makePrism(const Polygon& convexCcw) {
  const int k = static_cast<int>(convexCcw.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& p : convexCcw.vertices) vertices->emplace_back(p.x(), p.y(), -kHalfThickness);
  for (const auto& p : convexCcw.vertices) vertices->emplace_back(p.x(), p.y(), kHalfThickness);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(k);  // bottom cap, clockwise seen from above so its normal points down
  for (int i = k - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(k);  // top cap
  for (int i = 0; i < k; ++i) faces->push_back(k + i);
  for (int i = 0; i < k; ++i) {  // side quads, outward for a counter-clockwise footprint
    const int j = (i + 1) % k;
    faces->insert(faces->end(), {4, i, j, k + j, k + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, k + 2, faces);
}

fcl::Transform3d toFcl(const Pose2& pose) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(pose.theta, fcl::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = fcl::Vector3d(pose.x, pose.y, 0.0);
  return tf;
}

const fcl::CollisionRequestd& collisionRequest() {
  static const fcl::CollisionRequestd request = [] {
    fcl::CollisionRequestd r;
    r.num_max_contacts = 1;
    r.enable_contact = false;
    r.gjk_solver_type = fcl::GST_INDEP;
    return r;
  }();
  return request;
}

}  // namespace

struct CollisionShape::Impl {
  Polygon polygon;
  std::vector<Polygon> pieces;
  std::vector<ConvexPiece> convex;
  double boundingRadius = 0.0;
};

CollisionShape::CollisionShape(const Polygon& bodyFramePolygon) {
  auto impl = std::make_shared<Impl>();
  impl->polygon = counterClockwise(bodyFramePolygon);
  impl->pieces = convexDecomposition(impl->polygon);
  for (const auto& piece : impl->pieces) {
    const Vec2 center = centroid(piece);
    impl->convex.push_back({makePrism(piece), center, mamp::boundingRadius(piece, center)});
  }
  impl->boundingRadius = mamp::boundingRadius(impl->polygon, Vec2::Zero());
  impl_ = std::move(impl);
}

const Polygon& CollisionShape::polygon() const { return impl_->polygon; }
const std::vector<Polygon>& CollisionShape::convexPieces() const { return impl_->pieces; }
double CollisionShape::boundingRadius() const { return impl_->boundingRadius; }

Aabb2 CollisionShape::bounds(const Pose2& pose) const {
  Aabb2 box;
  for (const auto& p : impl_->polygon.vertices) box.expand(transformPoint(pose, p));
  return box;
}

bool shapesCollide(const CollisionShape& a, const Pose2& poseA, const CollisionShape& b,
                   const Pose2& poseB) {
  const auto& pa = a.impl().convex;
  const auto& pb = b.impl().convex;
  const fcl::Transform3d tfA = toFcl(poseA);
  const fcl::Transform3d tfB = toFcl(poseB);
  for (const auto& pieceA : pa) {
    const Vec2 centerA = transformPoint(poseA, pieceA.center);
    for (const auto& pieceB : pb) {
      const Vec2 centerB = transformPoint(poseB, pieceB.center);
      const double reach = pieceA.radius + pieceB.radius;
      if ((centerA - centerB).squaredNorm() > reach * reach) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(pieceA.prism.get(), tfA, pieceB.prism.get(), tfB, collisionRequest(), result) > 0)
        return true;
    }
  }
  return false;
}

bool capsulesCollide(const Capsule& a, const Capsule& b) {
  if (!a.bounds().overlaps(b.bounds())) return false;
  auto place = [](const Capsule& c) {
    const Vec2 axis = c.b - c.a;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    // fcl::Capsule lies along its local z axis: turn z onto x, then x onto the segment.
    tf.linear() = (Eigen::AngleAxisd(std::atan2(axis.y(), axis.x()), fcl::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(kPi / 2.0, fcl::Vector3d::UnitY()))
                      .toRotationMatrix();
    const Vec2 mid = 0.5 * (c.a + c.b);
    tf.translation() = fcl::Vector3d(mid.x(), mid.y(), 0.0);
    return tf;
  };
  const fcl::Capsuled shapeA(a.radius, (a.b - a.a).norm());
  const fcl::Capsuled shapeB(b.radius, (b.b - b.a).norm());
  fcl::CollisionResultd result;
  return fcl::collide(&shapeA, place(a), &shapeB, place(b), collisionRequest(), result) > 0;
}

}  // namespace mamp
