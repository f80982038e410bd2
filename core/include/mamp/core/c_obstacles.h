// C-obstacle slices, after Lozano-Perez: for one shape of configuration-space cell (an x-y box of
// half-sides (halfX, halfY) about its centre and an interval of orientations), the convex regions
// of cell centres where a rigid body made of convex pieces surely collides with convex obstacle
// pieces, and where it may. A cell whose centre lies in no `mayHit` region is surely free
// (EMPTY); one whose centre lies in a `surelyHit` region surely collides (FULL). Both hold for
// every configuration of the closed cell, not only its centre (docs/planners.md gives the proof).
#pragma once

#include <vector>

#include "mamp/core/polygon.h"

namespace mamp {

struct CellShape {
  double halfX = 0.0;
  double halfY = 0.0;
  double thetaLow = 0.0;  // the orientations of the cell: [thetaLow, thetaHigh]
  double thetaHigh = 0.0;
};

struct ConvexRegion {
  Polygon polygon;  // convex, counter-clockwise
  Aabb2 bounds;
};

struct CObstacleSlice {
  /// Every configuration of a cell whose centre is outside all of these is clear.
  std::vector<ConvexRegion> mayHit;
  /// Every configuration of a cell whose centre is inside one of these collides.
  std::vector<ConvexRegion> surelyHit;
};

/// `bodyPieces` in the body frame (rotations are about its origin), `obstaclePieces` in the world
/// frame; touching counts as colliding.
CObstacleSlice cObstacleSlice(const std::vector<Polygon>& bodyPieces,
                              const std::vector<Polygon>& obstaclePieces, const CellShape& cell);

/// Classifying a centre against a slice: `margin` absorbs rounding (regions are grown by it for
/// mayHit and shrunk by it for surelyHit).
bool centreMayHit(const CObstacleSlice& slice, const Vec2& centre, double margin);
bool centreSurelyHits(const CObstacleSlice& slice, const Vec2& centre, double margin);

/// The same for leaving the workspace, which bounds the centres by coordinate alone: a cell may
/// leave when its centre's x is below mayBelow.x() or above mayAbove.x() (or likewise in y), and
/// surely leaves when below fullBelow or above fullAbove.
struct WorkspaceSlice {
  Vec2 mayBelow, mayAbove, fullBelow, fullAbove;
};
WorkspaceSlice workspaceSlice(const std::vector<Polygon>& bodyPieces, const Aabb2& workspace,
                              const CellShape& cell);
bool centreMayLeave(const WorkspaceSlice& slice, const Vec2& centre, double margin);
bool centreSurelyLeaves(const WorkspaceSlice& slice, const Vec2& centre, double margin);

}  // namespace mamp
