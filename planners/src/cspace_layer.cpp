#include "mamp/planners/cspace/cspace_layer.h"

#include <algorithm>
#include <cmath>

#include "mamp/core/centre_spans.h"

namespace mamp::planners {

namespace {

void setBits(std::uint64_t* row, int first, int last) {
  for (int word = first / 64; word <= last / 64; ++word) {
    const int low = std::max(first, word * 64) - word * 64;
    const int high = std::min(last, word * 64 + 63) - word * 64;
    const std::uint64_t upTo =
        high == 63 ? ~std::uint64_t{0} : (std::uint64_t{1} << (high + 1)) - 1;
    row[word] |= upTo & ~((std::uint64_t{1} << low) - 1);
  }
}

/// Cells of a slice that may leave the workspace, or surely do, decided by coordinates alone.
void markLeaving(CSpaceLayer::Slice& out, int firstRow, std::size_t words, const Se2CellGrid& grid,
                 const CentreGrid& centres, double margin, const WorkspaceSlice& leave) {
  const int cells = static_cast<int>(grid.cellsX);
  auto column = [&](double x, bool up) {  // last column below x, or first above it
    const double i = (x - centres.originX) / centres.cellX - 0.5;
    return up ? clampedIndex(std::floor(i) + 1.0, 0, cells)
              : clampedIndex(std::ceil(i) - 1.0, -1, cells - 1);
  };
  const int mayLeft = column(leave.mayBelow.x() + margin, false);
  const int mayRight = column(leave.mayAbove.x() - margin, true);
  const int fullLeft = column(leave.fullBelow.x() - margin, false);
  const int fullRight = column(leave.fullAbove.x() + margin, true);
  for (std::uint32_t r = 0; r < out.rowCount; ++r) {
    const int row = firstRow + static_cast<int>(r);
    const double y = centres.originY + (row + 0.5) * centres.cellY;
    std::uint64_t* may = out.may.data() + r * words;
    std::uint64_t* full = out.full.data() + r * words;
    if (y < leave.fullBelow.y() - margin || y > leave.fullAbove.y() + margin) {
      setBits(full, 0, cells - 1);
      setBits(may, 0, cells - 1);
      continue;
    }
    if (y < leave.mayBelow.y() + margin || y > leave.mayAbove.y() - margin) {
      setBits(may, 0, cells - 1);
    } else {
      if (mayLeft >= 0) setBits(may, 0, mayLeft);
      if (mayRight < cells) setBits(may, mayRight, cells - 1);
    }
    if (fullLeft >= 0) setBits(full, 0, fullLeft);
    if (fullRight < cells) setBits(full, fullRight, cells - 1);
  }
}

}  // namespace

std::size_t CSpaceLayer::bytes() const {
  std::size_t total = sizeof(*this);
  for (const Slice& s : slices) total += sizeof(s) + 8 * (s.full.size() + s.may.size());
  return total;
}

CSpaceLayer buildCSpaceLayer(const std::vector<Polygon>& bodyPieces,
                             const std::vector<Polygon>& obstaclePieces, const Se2CellGrid& grid,
                             double margin, const Aabb2* workspace, std::uint32_t distinctSlices) {
  CSpaceLayer layer;
  layer.wordsPerRow = (grid.cellsX + 63) / 64;
  layer.slices.resize(grid.cellsTheta);
  const CentreGrid centres{grid.x0,
                           grid.y0,
                           grid.cellX,
                           grid.cellY,
                           static_cast<int>(grid.cellsX),
                           static_cast<int>(grid.cellsY)};
  const std::size_t words = layer.wordsPerRow;
  const CellShape shape = grid.shape(CellKey::make(0, 0, 0, 0));
  const CObstacleSlicer slicer(bodyPieces, obstaclePieces, shape.halfX, shape.halfY,
                               0.5 * grid.cellTheta);
  // A period that does not divide the slices would copy the wrong ones: no copies then.
  const std::uint32_t period = distinctSlices > 0 && distinctSlices < grid.cellsTheta &&
                                       grid.cellsTheta % distinctSlices == 0
                                   ? distinctSlices
                                   : grid.cellsTheta;
  for (std::uint32_t t = 0; t < grid.cellsTheta; ++t) {
    if (t >= period) {
      layer.slices[t] = layer.slices[t - period];
      continue;
    }
    const CObstacleSlice slice = slicer.slice(grid.centre(CellKey::make(0, 0, 0, t)).theta);
    // The rows this slice may touch: those of its may-hit regions' boxes (full ones lie inside),
    // or all of them when leaving the workspace counts.
    Aabb2 extent;
    for (const ConvexRegion& region : slice.mayHit) extent.expand(region.bounds);
    if (workspace)
      extent.expand(
          Aabb2{{grid.x0, grid.y0},
                {grid.x0 + grid.cellsX * grid.cellX, grid.y0 + grid.cellsY * grid.cellY}});
    if (extent.empty()) continue;
    const double pad = margin + grid.cellY;
    const int firstRow = clampedIndex(std::floor((extent.min.y() - pad - grid.y0) / grid.cellY), 0,
                                      static_cast<int>(grid.cellsY));
    const int lastRow = clampedIndex(std::ceil((extent.max.y() + pad - grid.y0) / grid.cellY), -1,
                                     static_cast<int>(grid.cellsY) - 1);
    CSpaceLayer::Slice& out = layer.slices[t];
    if (lastRow < firstRow) continue;
    out.firstRow = static_cast<std::uint32_t>(firstRow);
    out.rowCount = static_cast<std::uint32_t>(lastRow - firstRow + 1);
    out.full.assign(out.rowCount * words, 0);
    out.may.assign(out.rowCount * words, 0);
    auto rowOf = [&](std::vector<std::uint64_t>& bits, int row) {
      return bits.data() + static_cast<std::size_t>(row - firstRow) * words;
    };
    for (const ConvexRegion& region : slice.mayHit)
      forEachCentreSpan(region.polygon, centres, margin, [&](int row, int first, int last) {
        setBits(rowOf(out.may, row), first, last);
      });
    if (workspace)
      markLeaving(out, firstRow, words, grid, centres, margin,
                  workspaceSlice(bodyPieces, *workspace, grid.shape(CellKey::make(0, 0, 0, t))));
    for (const ConvexRegion& region : slice.surelyHit)
      forEachCentreSpan(region.polygon, centres, -margin, [&](int row, int first, int last) {
        if (row >= firstRow && row <= lastRow) setBits(rowOf(out.full, row), first, last);
      });
  }
  return layer;
}

}  // namespace mamp::planners
