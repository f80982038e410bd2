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

/// Builds the slices of one cell size (halfX, halfY, and an orientation interval 2 * halfTurn
/// wide) for any orientation: what depends only on the obstacles and the size (their eroded cores)
/// is computed once. `bodyPieces` in the body frame (rotations are about its origin),
/// `obstaclePieces` in the world frame; touching counts as colliding.
class CObstacleSlicer {
 public:
  CObstacleSlicer(std::vector<Polygon> bodyPieces, std::vector<Polygon> obstaclePieces,
                  double halfX, double halfY, double halfTurn);
  /// The slice of cells of this size with orientations [middle - halfTurn, middle + halfTurn].
  CObstacleSlice slice(double middle) const;

  /// A body piece turned to one orientation: what each obstacle is combined with.
  struct TurnedPiece {
    Polygon sweptBack;  // -(hull swept over the orientations, grown by the box)
    Polygon coreAll;    // -(points inside for every configuration of the cell)
    Polygon back;       // -(the piece at the middle orientation)
  };
  TurnedPiece turnedPiece(std::size_t piece, double middle) const;
  /// Adds the regions of one (body piece, obstacle piece) pair to `out`.
  void addPair(const TurnedPiece& turned, std::size_t piece, std::size_t obstacle,
               CObstacleSlice& out) const;
  /// Centres farther than this from an obstacle piece's box meet none of its regions with the
  /// body piece (the swept hull's radius plus the box).
  const Vec2& reach(std::size_t piece) const { return reach_[piece]; }
  std::size_t pieceCount() const { return body_.size(); }
  std::size_t obstacleCount() const { return obstacles_.size(); }

 private:
  std::vector<Polygon> body_, obstacles_;
  double halfX_, halfY_, halfTurn_;
  Polygon box_;
  std::vector<double> turnShift_;                    // per body piece: radius * halfTurn
  std::vector<Vec2> reach_;                          // per body piece
  std::vector<std::vector<Polygon>> obstacleCores_;  // [piece][obstacle]: by box and turn
};

/// One slice on its own (a CObstacleSlicer used once).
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
