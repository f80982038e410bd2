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

CObstacleSlicer::CObstacleSlicer(std::vector<Polygon> bodyPieces,
                                 std::vector<Polygon> obstaclePieces, double halfX, double halfY,
                                 double halfTurn)
    : body_(std::move(bodyPieces)),
      obstacles_(std::move(obstaclePieces)),
      halfX_(halfX),
      halfY_(halfY),
      halfTurn_(halfTurn),
      box_(centeredBox(halfX, halfY)) {
  // Turning by at most halfTurn moves a point of a piece at most its radius * halfTurn.
  for (const Polygon& piece : body_) {
    const double radius = radiusAboutOrigin(piece);
    turnShift_.push_back(radius * halfTurn_);
    // The swept hull's tangent points lie within radius / cos(pi / 8) of the origin.
    const double r = radius / std::cos(kPi / 8.0) * (1.0 + 1e-9);
    reach_.emplace_back(r + halfX_, r + halfY_);
  }
  for (double shift : turnShift_) {
    obstacleCores_.emplace_back();
    for (const Polygon& obstacle : obstacles_)
      obstacleCores_.back().push_back(erodedConvex(obstacle, shift, halfX_, halfY_));
  }
}

CObstacleSlicer::TurnedPiece CObstacleSlicer::turnedPiece(std::size_t i, double middle) const {
  const Polygon& piece = body_[i];
  TurnedPiece turned;
  // May hit: the obstacle grown by the hull the piece sweeps over the orientations and the box.
  turned.sweptBack =
      negated(minkowskiSum(sweptHull(piece, middle - halfTurn_, middle + halfTurn_), box_));
  // Surely hits: a point that stays inside the piece for every configuration of the cell meets
  // the obstacle, or a point of the piece at the centre stays inside the obstacle.
  Polygon middlePiece;
  for (const Vec2& v : piece.vertices) middlePiece.vertices.push_back(rotate(v, middle));
  turned.coreAll = negated(erodedConvex(middlePiece, turnShift_[i], halfX_, halfY_));
  turned.back = negated(middlePiece);
  return turned;
}

void CObstacleSlicer::addPair(const TurnedPiece& turned, std::size_t i, std::size_t j,
                              CObstacleSlice& out) const {
  addRegion(out.mayHit, minkowskiSum(obstacles_[j], turned.sweptBack));
  if (turned.coreAll.size() >= 3)
    addRegion(out.surelyHit, minkowskiSum(obstacles_[j], turned.coreAll));
  if (obstacleCores_[i][j].size() >= 3)
    addRegion(out.surelyHit, minkowskiSum(obstacleCores_[i][j], turned.back));
}

CObstacleSlice CObstacleSlicer::slice(double middle) const {
  CObstacleSlice slice;
  slice.mayHit.reserve(body_.size() * obstacles_.size());
  for (std::size_t i = 0; i < body_.size(); ++i) {
    const TurnedPiece turned = turnedPiece(i, middle);
    for (std::size_t j = 0; j < obstacles_.size(); ++j) addPair(turned, i, j, slice);
  }
  return slice;
}

CObstacleSlice cObstacleSlice(const std::vector<Polygon>& bodyPieces,
                              const std::vector<Polygon>& obstaclePieces, const CellShape& cell) {
  return CObstacleSlicer(bodyPieces, obstaclePieces, cell.halfX, cell.halfY,
                         0.5 * (cell.thetaHigh - cell.thetaLow))
      .slice(0.5 * (cell.thetaLow + cell.thetaHigh));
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
