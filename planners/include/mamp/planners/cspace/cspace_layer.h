// One obstacle set's part of a certified configuration space, for one moving body on one grid:
// per theta slice, the rows of level-0 cells it touches, as two bit rows each: `full` (the body
// surely collides with the set anywhere in the cell) and `may` (it may). The scene's fixed
// obstacles make one layer, each object held still another; a query ORs its layers together.
#pragma once

#include <cstdint>
#include <vector>

#include "mamp/core/polygon.h"
#include "mamp/planners/cspace/cell_key.h"

namespace mamp::planners {

struct CSpaceLayer {
  struct Slice {
    std::uint32_t firstRow = 0;
    std::uint32_t rowCount = 0;
    std::vector<std::uint64_t> full;  // rowCount rows of wordsPerRow words
    std::vector<std::uint64_t> may;
  };
  std::uint32_t wordsPerRow = 0;
  std::vector<Slice> slices;  // one per theta cell

  std::size_t bytes() const;
};

/// Rasterises the C-obstacles of `obstaclePieces` (convex, world frame) for the body made of
/// `bodyPieces` (convex, body frame) at the centres of every level-0 cell of `grid`. `margin`
/// absorbs rounding: regions are grown by it for `may` and shrunk by it for `full`. With a
/// `workspace`, leaving it counts as colliding too. With `distinctSlices` below the grid's theta
/// cells (a body symmetric under a turn of that many slices), slice t + distinctSlices is a copy
/// of slice t.
CSpaceLayer buildCSpaceLayer(const std::vector<Polygon>& bodyPieces,
                             const std::vector<Polygon>& obstaclePieces, const Se2CellGrid& grid,
                             double margin, const Aabb2* workspace = nullptr,
                             std::uint32_t distinctSlices = 0);

}  // namespace mamp::planners
