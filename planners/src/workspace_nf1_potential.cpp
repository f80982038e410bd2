#include "mamp/planners/workspace_nf1_potential.h"

#include <algorithm>
#include <cmath>

#include "mamp/core/convex_decomposition.h"
#include "mamp/core/object_space.h"

namespace mamp::planners {

namespace ob = ompl::base;

namespace {

/// Principal direction of the polygon's area (second moments about `center`).
Vec2 principalAxis(const Polygon& anyOrientation, const Vec2& center) {
  const Polygon body = counterClockwise(anyOrientation);  // the moment sums flip sign otherwise
  double ixx = 0, iyy = 0, ixy = 0;
  const auto& v = body.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 p = v[i] - center, q = v[(i + 1) % v.size()] - center;
    const double c = cross(p, q);
    ixx += c * (p.y() * p.y() + p.y() * q.y() + q.y() * q.y());
    iyy += c * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x());
    ixy += c * (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y());
  }
  // Second moments of x and y (up to a common factor): Sxx ~ iyy, Syy ~ ixx, Sxy ~ ixy / 2.
  const double sxx = iyy, syy = ixx, sxy = 0.5 * ixy;
  const double spread = std::hypot(sxx - syy, 2 * sxy);
  if (spread <= 1e-9 * std::abs(sxx + syy)) {
    // Isotropic (square, regular polygon): use the direction of the farthest vertex.
    Vec2 far = v.front() - center;
    for (const auto& p : v)
      if ((p - center).squaredNorm() > far.squaredNorm() + 1e-12) far = p - center;
    return far.normalized();
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return {std::cos(angle), std::sin(angle)};
}

std::vector<Polygon> convexPiecesOf(const std::vector<Polygon>& obstacles) {
  std::vector<Polygon> pieces;
  for (const auto& obstacle : obstacles)
    for (auto& piece : convexDecomposition(obstacle)) pieces.push_back(std::move(piece));
  return pieces;
}

OccupancyBitmap bitmapOf(const Aabb2& area, const std::vector<Polygon>& convexObstacles,
                         unsigned bitmapCells) {
  const double cell = std::max(area.width(), area.height()) / bitmapCells;
  const int cellsX = std::max(1, static_cast<int>(std::ceil(area.width() / cell - 1e-9)));
  const int cellsY = std::max(1, static_cast<int>(std::ceil(area.height() / cell - 1e-9)));
  OccupancyBitmap bitmap(area, cellsX, cellsY);
  for (const auto& piece : convexObstacles) bitmap.rasterizeConvex(piece);
  return bitmap;
}

/// `bitmap` (the workspace's) with every obstacle and the border grown by `radius` (cells by their
/// centres), on top of the cells the obstacles touch.
OccupancyBitmap grownBitmap(OccupancyBitmap bitmap, const std::vector<Polygon>& convexObstacles,
                            double radius) {
  if (radius <= 0.0) return bitmap;
  for (const auto& piece : convexObstacles) bitmap.blockNearConvex(piece, radius);
  bitmap.blockNearBorder(radius);
  return bitmap;
}

}  // namespace

OccupancyBitmap workspaceBitmap(const RigidBodyWorkspace& workspace, unsigned bitmapCells) {
  return bitmapOf(workspace.workspace, convexPiecesOf(workspace.staticObstacles), bitmapCells);
}

Vec2 WorkspaceNf1Potential::bodyCentre(const Polygon& body) {
  const Vec2 center = centroid(body);
  if (containsPoint(body, center)) return center;
  // Non-convex body with its centroid outside: use the largest convex piece's centroid.
  const auto pieces = convexDecomposition(body);
  const auto largest =
      std::max_element(pieces.begin(), pieces.end(), [](const Polygon& a, const Polygon& b) {
        return std::abs(signedArea(a)) < std::abs(signedArea(b));
      });
  return centroid(*largest);
}

std::vector<Vec2> WorkspaceNf1Potential::chooseControlPoints(const Polygon& body) {
  const Vec2 center = bodyCentre(body);
  const Vec2 axis = principalAxis(body, center);
  double low = 0.0, high = 0.0;
  for (const auto& p : body.vertices) {
    low = std::min(low, (p - center).dot(axis));
    high = std::max(high, (p - center).dot(axis));
  }
  std::vector<Vec2> points;
  for (double reach : {high, low}) {
    Vec2 point = center + 0.8 * reach * axis;
    for (int i = 0; i < 20 && !containsPoint(body, point); ++i)
      point = center + 0.8 * (point - center);
    if (!containsPoint(body, point)) point = center;
    points.push_back(point);
  }
  return points;
}

WorkspaceNf1Potential::WorkspaceNf1Potential(RigidBodyWorkspace workspace, unsigned bitmapCells,
                                             Arbitration arbitration, double epsilon,
                                             bool centreField)
    : workspace_(std::move(workspace)),
      obstaclePieces_(convexPiecesOf(workspace_.staticObstacles)),
      bitmap_(bitmapOf(workspace_.workspace, obstaclePieces_, bitmapCells)),
      arbitration_(arbitration),
      epsilon_(epsilon),
      controlPoints_(chooseControlPoints(workspace_.body)) {
  if (!centreField) return;
  const Vec2 centre = bodyCentre(workspace_.body);
  const double halfDiagonal = 0.5 * std::hypot(bitmap_.cellWidth(), bitmap_.cellHeight());
  // The checker tests the body grown by the clearance: its disk about the centre is larger.
  const Polygon& checked =
      workspace_.checkedBody.size() >= 3 ? workspace_.checkedBody : workspace_.body;
  const double inner = containsPoint(checked, centre) ? boundaryDistance(checked, centre) : 0.0;
  controlPoints_.push_back(centre);
  grownBitmap_ = grownBitmap(bitmap_, obstaclePieces_, inner - halfDiagonal);
}

bool WorkspaceNf1Potential::prepare(const StateGrid&, const ob::SpaceInformationPtr&, CellValidity&,
                                    const ob::State* goal, const ob::PlannerTerminationCondition&) {
  const Pose2 goalPose = poseOf(goal);
  fields_.clear();
  fields_.reserve(controlPoints_.size());
  unreachedPenalty_.clear();
  for (std::size_t i = 0; i < controlPoints_.size(); ++i) {
    const OccupancyBitmap& bitmap = i == 2 ? *grownBitmap_ : bitmap_;
    fields_.emplace_back(bitmap, transformPoint(goalPose, controlPoints_[i]));
    // A control point in a blocked or cut-off bitmap cell ranks below every fully reached pose.
    unreachedPenalty_.push_back(2.0 * fields_.back().maxReached() + 2.0);
  }
  return true;
}

double WorkspaceNf1Potential::value(std::size_t, const ob::State* state) const {
  const Pose2 pose = poseOf(state);
  // One rotation for every control point (this runs for every cell the search meets).
  if (!(pose.theta == turnedTheta_)) {
    turnedTheta_ = pose.theta;
    turnedCos_ = std::cos(pose.theta);
    turnedSin_ = std::sin(pose.theta);
  }
  const double c = turnedCos_, s = turnedSin_;
  double sum = 0.0, low = std::numeric_limits<double>::infinity(), high = 0.0;
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const std::uint32_t raw = fields_[i].at(pose.position() + rotate(controlPoints_[i], c, s));
    const double v = raw == Nf1Field::kUnreached ? unreachedPenalty_[i] : static_cast<double>(raw);
    sum += v;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  return arbitration_ == Arbitration::Sum ? sum : low + epsilon_ * high;
}

}  // namespace mamp::planners
