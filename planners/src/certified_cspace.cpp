#include "mamp/planners/cspace/certified_cspace.h"

#include <algorithm>

#include "mamp/core/convex_decomposition.h"
#include "mamp/core/convex_geometry.h"
#include "mamp/core/timing.h"

namespace mamp::planners {

namespace {

std::vector<Polygon> piecesOf(const std::vector<Polygon>& polygons) {
  std::vector<Polygon> pieces;
  for (const Polygon& polygon : polygons)
    for (Polygon& piece : convexDecomposition(polygon)) pieces.push_back(std::move(piece));
  return pieces;
}

void orInto(std::vector<std::uint64_t>& bits, const std::vector<std::uint64_t>& layerBits,
            std::size_t offset) {
  for (std::size_t i = 0; i < layerBits.size(); ++i) bits[offset + i] |= layerBits[i];
}

}  // namespace

Se2CellGrid se2CellGrid(const Aabb2& workspace, unsigned positionCells, unsigned thetaCells) {
  Se2CellGrid grid;
  grid.x0 = workspace.min.x();
  grid.y0 = workspace.min.y();
  grid.cellsX = grid.cellsY = positionCells;
  grid.cellsTheta = thetaCells;
  grid.cellX = workspace.width() / positionCells;
  grid.cellY = workspace.height() / positionCells;
  grid.cellTheta = kTwoPi / thetaCells;
  return grid;
}

CellKey Se2CellGrid::levelZeroCellOf(const Pose2& pose) const {
  auto index = [](double offset, double cell, std::uint32_t cells) {
    const double i = std::floor(offset / cell);
    if (!(i >= 0.0)) return std::uint32_t{0};
    return std::min(static_cast<std::uint32_t>(std::min(i, 4.0e9)), cells - 1);
  };
  std::uint32_t t = index(wrapAngle(pose.theta) + kPi, cellTheta, cellsTheta + 1) % cellsTheta;
  return CellKey::make(0, index(pose.x - x0, cellX, cellsX), index(pose.y - y0, cellY, cellsY), t);
}

CertifiedCSpace::CertifiedCSpace(const RigidBodyWorkspace& workspace, const Se2CellGrid& grid,
                                 const std::shared_ptr<CSpaceCache>& cache)
    : grid_(grid), words_((grid.cellsX + 63) / 64) {
  const auto begin = Clock::now();
  const Aabb2& area = workspace.workspace;
  const double scale = std::max({area.width(), area.height(), 1.0});
  margin_ = 1e-7 * scale;
  workspace_ = area;
  bodyPieces_ = convexDecomposition(workspace.checkedBody);

  // The fixed obstacles and the workspace's bounds make one layer; each held object one.
  const auto fixedEnd =
      workspace.staticObstacles.begin() + static_cast<long>(workspace.fixedObstacleCount);
  const std::vector<Polygon> fixedPieces = piecesOf({workspace.staticObstacles.begin(), fixedEnd});

  auto keyOf = [&](const std::vector<Polygon>& obstacles, const Aabb2* bounds) {
    ContentHash hash;
    hash.add(grid_).add(margin_).add(workspace.checkedBody);
    if (bounds)
      hash.add(bounds->min.x()).add(bounds->min.y()).add(bounds->max.x()).add(bounds->max.y());
    for (const Polygon& p : obstacles) hash.add(p);
    return hash.value();
  };
  auto layerOf = [&](const std::vector<Polygon>& pieces, const Aabb2* bounds) {
    auto build = [&] {
      ++stats_.layersBuilt;
      return buildCSpaceLayer(bodyPieces_, pieces, grid_, margin_, bounds);
    };
    if (!cache) return std::make_shared<const CSpaceLayer>(build());
    const unsigned builtBefore = stats_.layersBuilt;
    auto layer = cache->layer(keyOf(pieces, bounds), build);
    if (stats_.layersBuilt == builtBefore) ++stats_.layersReused;
    return layer;
  };

  std::vector<std::shared_ptr<const CSpaceLayer>> layers{layerOf(fixedPieces, &area)};
  obstaclePieces_ = fixedPieces;
  for (auto held = fixedEnd; held != workspace.staticObstacles.end(); ++held) {
    std::vector<Polygon> pieces = convexDecomposition(*held);
    layers.push_back(layerOf(pieces, nullptr));
    obstaclePieces_.insert(obstaclePieces_.end(), pieces.begin(), pieces.end());
  }

  const std::size_t rows = std::size_t{grid_.cellsTheta} * grid_.cellsY;
  full_.assign(rows * words_, 0);
  may_.assign(rows * words_, 0);
  for (const auto& layer : layers)
    for (std::uint32_t t = 0; t < grid_.cellsTheta; ++t) {
      const CSpaceLayer::Slice& slice = layer->slices[t];
      const std::size_t offset = rowIndex(slice.firstRow, t) * words_;
      orInto(full_, slice.full, offset);
      orInto(may_, slice.may, offset);
    }
  for (std::size_t w = 0; w < full_.size(); ++w) {
    const auto full = static_cast<std::uint64_t>(__builtin_popcountll(full_[w]));
    stats_.fullCells += full;
    stats_.mixedCells += static_cast<std::uint64_t>(__builtin_popcountll(may_[w] & ~full_[w]));
  }
  stats_.emptyCells = grid_.levelZeroCount() - stats_.fullCells - stats_.mixedCells;
  stats_.seconds = secondsSince(begin);
}

std::vector<std::uint64_t> CertifiedCSpace::passableRows() const {
  std::vector<std::uint64_t> rows(full_.size());
  const std::uint64_t lastWordMask =
      grid_.cellsX % 64 == 0 ? ~std::uint64_t{0} : (std::uint64_t{1} << (grid_.cellsX % 64)) - 1;
  for (std::size_t w = 0; w < rows.size(); ++w) {
    rows[w] = ~full_[w];
    if (w % words_ == words_ - 1) rows[w] &= lastWordMask;
  }
  return rows;
}

const CertifiedCSpace::Slices& CertifiedCSpace::slicesFor(const CellKey& key) {
  const auto id = std::make_pair(key.level(), key.t());
  auto found = slices_.find(id);
  if (found == slices_.end()) {
    const CellShape shape = grid_.shape(key);
    found = slices_
                .emplace(id, Slices{cObstacleSlice(bodyPieces_, obstaclePieces_, shape),
                                    workspaceSlice(bodyPieces_, workspace_, shape)})
                .first;
  }
  return found->second;
}

CellClass CertifiedCSpace::classify(const CellKey& key) {
  if (key.level() == 0) return levelZeroClass(key.x(), key.y(), key.t());
  ++stats_.refinedClassifications;
  const Slices& slices = slicesFor(key);
  const Pose2 centre = grid_.centre(key);
  const Vec2 point(centre.x, centre.y);
  if (centreSurelyLeaves(slices.leaving, point, margin_) ||
      centreSurelyHits(slices.obstacles, point, margin_))
    return CellClass::Full;
  return centreMayLeave(slices.leaving, point, margin_) ||
                 centreMayHit(slices.obstacles, point, margin_)
             ? CellClass::Mixed
             : CellClass::Empty;
}

}  // namespace mamp::planners
