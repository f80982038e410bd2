#include "mamp/planners/cspace/certified_cspace.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mamp/core/convex_decomposition.h"
#include "mamp/core/convex_geometry.h"
#include "mamp/core/polygon_symmetry.h"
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

/// One slice (a level and an orientation interval), built pair by pair as cells need them: a
/// centre is tested only against the (body piece, obstacle piece) pairs whose regions can reach
/// it, and each pair's regions are made the first time a centre comes near.
struct CertifiedCSpace::SliceIndex {
  const CObstacleSlicer& slicer;
  const std::vector<Aabb2>& obstacleBounds;
  double middle;
  WorkspaceSlice leaving;
  std::vector<std::unique_ptr<CObstacleSlicer::TurnedPiece>> turned;  // per body piece
  std::vector<std::unique_ptr<CObstacleSlice>> pairs;  // [piece * obstacles + obstacle]
  unsigned pairsBuilt = 0;

  SliceIndex(const CObstacleSlicer& s, const std::vector<Aabb2>& bounds, double m,
             WorkspaceSlice leave)
      : slicer(s),
        obstacleBounds(bounds),
        middle(m),
        leaving(leave),
        turned(s.pieceCount()),
        pairs(s.pieceCount() * s.obstacleCount()) {}

  const CObstacleSlice& pair(std::size_t i, std::size_t j) {
    auto& built = pairs[i * slicer.obstacleCount() + j];
    if (!built) {
      if (!turned[i])
        turned[i] = std::make_unique<CObstacleSlicer::TurnedPiece>(slicer.turnedPiece(i, middle));
      built = std::make_unique<CObstacleSlice>();
      slicer.addPair(*turned[i], i, j, *built);
      ++pairsBuilt;
    }
    return *built;
  }

  CellClass classify(const Vec2& centre, double margin) {
    if (centreSurelyLeaves(leaving, centre, margin)) return CellClass::Full;
    bool may = centreMayLeave(leaving, centre, margin);
    for (std::size_t i = 0; i < slicer.pieceCount(); ++i) {
      const Vec2 reach = slicer.reach(i) + Vec2(margin, margin);
      for (std::size_t j = 0; j < slicer.obstacleCount(); ++j) {
        const Aabb2& box = obstacleBounds[j];
        if (centre.x() < box.min.x() - reach.x() || centre.x() > box.max.x() + reach.x() ||
            centre.y() < box.min.y() - reach.y() || centre.y() > box.max.y() + reach.y())
          continue;
        const CObstacleSlice& regions = pair(i, j);
        if (centreSurelyHits(regions, centre, margin)) return CellClass::Full;
        may = may || centreMayHit(regions, centre, margin);
      }
    }
    return may ? CellClass::Mixed : CellClass::Empty;
  }
};

CertifiedCSpace::CertifiedCSpace(const RigidBodyWorkspace& workspace, const Se2CellGrid& grid,
                                 std::shared_ptr<CSpaceCache> cache)
    : grid_(grid), words_((grid.cellsX + 63) / 64), cache_(std::move(cache)) {
  const auto begin = Clock::now();
  workspace_ = workspace.workspace;
  const double scale = std::max({workspace_.width(), workspace_.height(), 1.0});
  margin_ = 1e-7 * scale;
  bodyPieces_ = convexDecomposition(workspace.checkedBody);
  // A body turned onto itself to within a hundredth of the margin has the same C-obstacles to
  // within it: the margin, which absorbs rounding far smaller than itself, absorbs that too.
  symmetry_ = rotationalSymmetryOrder(workspace.checkedBody, 0.01 * margin_);
  const auto fixedEnd =
      workspace.staticObstacles.begin() + static_cast<long>(workspace.fixedObstacleCount);
  fixedPieces_ = piecesOf({workspace.staticObstacles.begin(), fixedEnd});
  allPieces_ = fixedPieces_;
  for (auto held = fixedEnd; held != workspace.staticObstacles.end(); ++held) {
    heldPieces_.push_back(convexDecomposition(*held));
    allPieces_.insert(allPieces_.end(), heldPieces_.back().begin(), heldPieces_.back().end());
  }
  for (const Polygon& piece : allPieces_) pieceBounds_.push_back(boundingBox(piece));
  layerKeyBase_ = ContentHash().add(grid_).add(margin_).add(workspace.checkedBody).value();
  known_ = ZeroedBytes(grid_.levelZeroCount());
  stats_.seconds = secondsSince(begin);
}

CertifiedCSpace::~CertifiedCSpace() = default;

void CertifiedCSpace::rasterise() {
  if (rasterised_) return;
  const auto begin = Clock::now();
  // The fixed obstacles and the workspace's bounds make one layer; each held object one.
  auto layerOf = [&](const std::vector<Polygon>& pieces, const Aabb2* bounds) {
    auto build = [&] {
      ++stats_.layersBuilt;
      return buildCSpaceLayer(bodyPieces_, pieces, grid_, margin_, bounds, distinctSlices(0));
    };
    if (!cache_) return std::make_shared<const CSpaceLayer>(build());
    ContentHash key;
    key.add(layerKeyBase_);
    if (bounds)
      key.add(bounds->min.x()).add(bounds->min.y()).add(bounds->max.x()).add(bounds->max.y());
    for (const Polygon& p : pieces) key.add(p);
    const unsigned builtBefore = stats_.layersBuilt;
    auto layer = cache_->layer(key.value(), build);
    if (stats_.layersBuilt == builtBefore) ++stats_.layersReused;
    return layer;
  };
  std::vector<std::shared_ptr<const CSpaceLayer>> layers{layerOf(fixedPieces_, &workspace_)};
  for (const auto& pieces : heldPieces_) layers.push_back(layerOf(pieces, nullptr));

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
  rasterised_ = true;
  known_ = ZeroedBytes();
  stats_.seconds += secondsSince(begin);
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

std::uint32_t CertifiedCSpace::distinctSlices(unsigned level) const {
  const std::uint32_t slices = grid_.cellsAt(grid_.cellsTheta, level);
  if (slices % symmetry_ == 0) return slices / symmetry_;
  // A quarter-turn body is a half-turn body too: when the quarters do not divide, the halves may.
  if (symmetry_ == 4 && slices % 2 == 0) return slices / 2;
  return slices;
}

CertifiedCSpace::SliceIndex& CertifiedCSpace::sliceFor(const CellKey& key) {
  if (slices_.size() <= key.level()) slices_.resize(key.level() + 1);
  auto& level = slices_[key.level()];
  if (level.empty()) level.resize(distinctSlices(key.level()));
  // The cells of a slice one period on meet the same C-obstacles: they share its index.
  std::unique_ptr<SliceIndex>& slot = level[key.t() % level.size()];
  if (slot) return *slot;
  const auto begin = Clock::now();
  const CellShape shape = grid_.shape(key);
  auto slicer = slicers_.find(key.level());
  if (slicer == slicers_.end())
    slicer =
        slicers_
            .emplace(key.level(), CObstacleSlicer(bodyPieces_, allPieces_, shape.halfX, shape.halfY,
                                                  0.5 * (shape.thetaHigh - shape.thetaLow)))
            .first;
  ++stats_.slices;
  auto index = std::make_unique<SliceIndex>(slicer->second, pieceBounds_,
                                            0.5 * (shape.thetaLow + shape.thetaHigh),
                                            workspaceSlice(bodyPieces_, workspace_, shape));
  stats_.seconds += secondsSince(begin);
  slot = std::move(index);
  return *slot;
}

CellClass CertifiedCSpace::classifyAlone(const CellKey& key) {
  ++stats_.cellsClassified;
  const Pose2 centre = grid_.centre(key);
  SliceIndex& slice = sliceFor(key);
  const auto begin = Clock::now();
  const unsigned before = slice.pairsBuilt;
  const CellClass c = slice.classify(Vec2(centre.x, centre.y), margin_);
  if (slice.pairsBuilt != before) stats_.seconds += secondsSince(begin);  // built regions
  return c;
}

CellClass CertifiedCSpace::classify(const CellKey& key) {
  if (key.level() == 0) return levelZeroClass(key.x(), key.y(), key.t());
  return classifyAlone(key);
}

}  // namespace mamp::planners
