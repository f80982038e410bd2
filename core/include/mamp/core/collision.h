// The collision engine adapter: the one place that talks to FCL. Bodies are extruded convex pieces
// (fcl::Convexd prisms, checked with FCL's own GJK, GST_INDEP), arm links are fcl::Capsuled.
// FCL 0.7's default libccd solver reports false contacts up to ~0.05 apart for Convex pairs, so
// it is never used here; tests/core/collision_property_test.cpp checks this file against the
// exact Boost.Geometry predicates.
#pragma once

#include <memory>
#include <vector>

#include "mamp/core/capsule.h"
#include "mamp/core/polygon.h"

namespace mamp {

/// A rigid planar body ready for collision queries: its polygon (body frame), split into convex
/// pieces, each with a bounding disk used to skip far pairs before calling FCL.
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

}  // namespace mamp
