#include "mamp/core/c_obstacles.h"

#include <cmath>

#include "mamp/core/convex_geometry.h"

namespace mamp {

namespace {

void addRegion(std::vector<ConvexRegion>& regions, Polygon polygon) {
  if (polygon.size() == 0) return;
  const Aabb2 bounds = boundingBox(polygon);
  regions.push_back({std::move(polygon), bounds});
}

}  // namespace

CObstacleSlice cObstacleSlice(const std::vector<Polygon>& bodyPieces,
                              const std::vector<Polygon>& obstaclePieces, const CellShape& cell) {
  CObstacleSlice slice;
  const double middle = 0.5 * (cell.thetaLow + cell.thetaHigh);
  const double halfTurn = 0.5 * (cell.thetaHigh - cell.thetaLow);
  const Polygon box = centeredBox(cell.halfX, cell.halfY);
  for (const Polygon& piece : bodyPieces) {
    // May hit: the obstacle grown by the hull the piece sweeps over the orientations and the box.
    const Polygon sweptBack =
        negated(minkowskiSum(sweptHull(piece, cell.thetaLow, cell.thetaHigh), box));
    // Surely hits: a point that stays inside the piece for every configuration of the cell meets
    // the obstacle, or a point of the piece at the centre stays inside the obstacle. Turning by at
    // most halfTurn moves a point of the piece at most radius * halfTurn.
    Polygon middlePiece;
    for (const Vec2& v : piece.vertices) middlePiece.vertices.push_back(rotate(v, middle));
    const double turnShift = radiusAboutOrigin(piece) * halfTurn;
    const Polygon coreAll = negated(erodedConvex(middlePiece, turnShift, cell.halfX, cell.halfY));
    const Polygon coreTurn = negated(erodedConvex(middlePiece, turnShift));
    const Polygon back = negated(middlePiece);
    for (const Polygon& obstacle : obstaclePieces) {
      addRegion(slice.mayHit, minkowskiSum(obstacle, sweptBack));
      if (coreAll.size() >= 3) addRegion(slice.surelyHit, minkowskiSum(obstacle, coreAll));
      const Polygon obstacleBoxCore = erodedConvex(obstacle, 0.0, cell.halfX, cell.halfY);
      if (coreTurn.size() >= 3 && obstacleBoxCore.size() >= 3)
        addRegion(slice.surelyHit, minkowskiSum(obstacleBoxCore, coreTurn));
      const Polygon obstacleCore = erodedConvex(obstacle, turnShift, cell.halfX, cell.halfY);
      if (obstacleCore.size() >= 3) addRegion(slice.surelyHit, minkowskiSum(obstacleCore, back));
    }
  }
  return slice;
}

bool centreMayHit(const CObstacleSlice& slice, const Vec2& centre, double margin) {
  for (const ConvexRegion& region : slice.mayHit)
    if (region.bounds.inflated(margin).contains(centre) &&
        convexContains(region.polygon, centre, margin))
      return true;
  return false;
}

bool centreSurelyHits(const CObstacleSlice& slice, const Vec2& centre, double margin) {
  for (const ConvexRegion& region : slice.surelyHit)
    if (region.bounds.contains(centre) && convexContains(region.polygon, centre, -margin))
      return true;
  return false;
}

WorkspaceSlice workspaceSlice(const std::vector<Polygon>& bodyPieces, const Aabb2& workspace,
                              const CellShape& cell) {
  const double middle = 0.5 * (cell.thetaLow + cell.thetaHigh);
  const double halfTurn = 0.5 * (cell.thetaHigh - cell.thetaLow);
  const Vec2 half(cell.halfX, cell.halfY);
  // Inside for every configuration: the swept hull, moved anywhere in the box, stays inside.
  Aabb2 swept;
  for (const Polygon& piece : bodyPieces)
    swept.expand(boundingBox(sweptHull(piece, cell.thetaLow, cell.thetaHigh)));
  // Outside for every configuration: some vertex stays beyond a side, however it turns (a vertex
  // at radius r moves at most r * halfTurn) and wherever the box puts it.
  Vec2 leastReach(INFINITY, INFINITY), mostReach(-INFINITY, -INFINITY);
  for (const Polygon& piece : bodyPieces)
    for (const Vec2& v : piece.vertices) {
      const Vec2 p = rotate(v, middle);
      const double turn = v.norm() * halfTurn;
      leastReach = leastReach.cwiseMin(p + Vec2(turn, turn));
      mostReach = mostReach.cwiseMax(p - Vec2(turn, turn));
    }
  WorkspaceSlice slice;
  slice.mayBelow = workspace.min + half - swept.min;
  slice.mayAbove = workspace.max - half - swept.max;
  slice.fullBelow = workspace.min - half - leastReach;
  slice.fullAbove = workspace.max + half - mostReach;
  return slice;
}

bool centreMayLeave(const WorkspaceSlice& s, const Vec2& c, double margin) {
  return c.x() < s.mayBelow.x() + margin || c.x() > s.mayAbove.x() - margin ||
         c.y() < s.mayBelow.y() + margin || c.y() > s.mayAbove.y() - margin;
}

bool centreSurelyLeaves(const WorkspaceSlice& s, const Vec2& c, double margin) {
  return c.x() < s.fullBelow.x() - margin || c.x() > s.fullAbove.x() + margin ||
         c.y() < s.fullBelow.y() - margin || c.y() > s.fullAbove.y() + margin;
}

}  // namespace mamp
