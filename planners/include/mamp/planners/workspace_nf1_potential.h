// The potential of Barraquand and Latombe for a rigid body: NF1 navigation functions computed on a
// workspace bitmap (obstacles and the objects held still rasterised) from the goal positions of
// two control points of the body, combined by an arbitration function:
//   sum:          U(q) = V1(a1(q)) + V2(a2(q))
//   min_eps_max:  U(q) = min_i Vi(ai(q)) + epsilon * max_i Vi(ai(q))
// Control points: the two ends of the body's principal axis, pulled 20 % towards its centroid
// (and further if needed) so that they lie inside the body. Far-apart points pin the orientation
// down best, and inside points are free whenever the body is, so their NF1 values exist along
// any valid path.
// With `centreField`, a third field knows the body's size: the body's centre on a bitmap whose
// obstacles (and border) are grown by the radius of the largest disk about the centre inside the
// body, less half a bitmap cell's diagonal. The centre of a valid body lies that far from every
// obstacle, so the field stays a relaxation, but gaps too narrow for the body no longer look
// open as they do to a point, and the search is not drawn into them.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "mamp/core/occupancy_bitmap.h"
#include "mamp/core/rigid_body_workspace.h"
#include "mamp/planners/grid_potential.h"
#include "mamp/planners/nf1.h"

namespace mamp::planners {

enum class Arbitration { Sum, MinPlusEpsilonMax };

/// The potential's bitmap: square cells, `bitmapCells` along the workspace's longer side, with
/// every static obstacle rasterised.
OccupancyBitmap workspaceBitmap(const RigidBodyWorkspace& workspace, unsigned bitmapCells);

class WorkspaceNf1Potential : public GridPotential {
 public:
  /// `bitmapCells`: cells along the workspace's longer side (square cells).
  WorkspaceNf1Potential(RigidBodyWorkspace workspace, unsigned bitmapCells, Arbitration arbitration,
                        double epsilon, bool centreField = true);

  std::string name() const override { return "workspace_nf1"; }
  bool prepare(const StateGrid& grid, const ompl::base::SpaceInformationPtr& si,
               CellValidity& validity, const ompl::base::State* goal,
               const ompl::base::PlannerTerminationCondition& ptc) override;
  double value(std::size_t cell, const ompl::base::State* state) const override;

  /// The points whose fields make the potential: the two control points, then the centre when
  /// the centre field is on.
  const std::vector<Vec2>& controlPoints() const { return controlPoints_; }
  const OccupancyBitmap& bitmap() const { return bitmap_; }
  const std::vector<Nf1Field>& fields() const { return fields_; }

  static std::vector<Vec2> chooseControlPoints(const Polygon& body);
  /// The centroid, or the largest convex piece's when the centroid lies outside the body.
  static Vec2 bodyCentre(const Polygon& body);

 private:
  RigidBodyWorkspace workspace_;
  std::vector<Polygon> obstaclePieces_;  // the static obstacles' convex pieces, for both bitmaps
  OccupancyBitmap bitmap_;
  std::optional<OccupancyBitmap> grownBitmap_;  // the centre field's, when on
  Arbitration arbitration_;
  double epsilon_;
  std::vector<Vec2> controlPoints_;
  std::vector<Nf1Field> fields_;
  std::vector<double> unreachedPenalty_;
  // The last orientation value() turned the control points to: a search meets its 26 neighbours
  // in three orientations, so most calls skip the sincos. (value() is not for several threads.)
  mutable double turnedTheta_ = std::numeric_limits<double>::quiet_NaN();
  mutable double turnedCos_ = 1.0, turnedSin_ = 0.0;
};

}  // namespace mamp::planners
