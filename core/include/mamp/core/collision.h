// The collision engine adapter: the one place that talks to FCL. A body's outline is extruded
// into walls (an fcl::BVHModel<OBBRSS> of triangles) and two bodies collide when FCL finds their
// walls crossing, or when one outline lies inside the other (a point-in-polygon test on one vertex
// of each settles that case, which walls cannot see). Arm links are capsules, tested in closed
// form in the plane (the distance between their centre segments against the sum of the radii):
// FCL's capsule distance gave the same answers at twenty times the cost.
// FCL 0.7's GJK is not used for polygons: with its default libccd solver it reports contacts up to
// ~0.05 apart for Convex pairs, and its own GJK (GST_INDEP) misses penetrations (0.02 deep seen)
// when it stops on a support point it had dropped from its simplex.
// tests/core/collision_property_test.cpp checks this file against the exact Boost.Geometry
// predicates.
#pragma once

#include <memory>
#include <vector>

#include "mamp/core/capsule.h"
#include "mamp/core/polygon.h"

namespace mamp {

/// A rigid planar body ready for collision queries: its polygon (body frame), its walls for FCL,
/// and its convex pieces (for rasterisation).
class CollisionShape {
 public:
  explicit CollisionShape(const Polygon& bodyFramePolygon);

  const Polygon& polygon() const;
  const std::vector<Polygon>& convexPieces() const;
  /// Radius of a disk about the body origin that contains the body.
  double boundingRadius() const;
  /// Tight axis-aligned box of the body placed at `pose`.
  Aabb2 bounds(const Pose2& pose) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// True when the two bodies, placed at their poses, overlap or touch.
bool shapesCollide(const CollisionShape& a, const Pose2& poseA, const CollisionShape& b,
                   const Pose2& poseB);

/// True when the two capsules overlap or touch.
bool capsulesCollide(const Capsule& a, const Capsule& b);

/// The distance between the capsules' surfaces: the centre segments' distance less the radii
/// (0 or less when they overlap or touch).
double capsuleSeparation(const Capsule& a, const Capsule& b);

}  // namespace mamp
