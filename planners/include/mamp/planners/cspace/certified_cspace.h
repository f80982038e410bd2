// The certified configuration space of one rigid-body query in SE(2): every cell of the grid is
// FULL (every configuration in it collides), EMPTY (every one is collision-free) or MIXED
// (neither is known). Level-0 cells come from bitmaps rasterised per theta slice (the fixed
// obstacles' layer and one layer per object held still, found in a CSpaceCache when an earlier
// query built them); finer cells, made when the planner refines, are classified one by one
// against the same C-obstacle slices at their own size. docs/planners.md gives the soundness
// argument; tests/planners/certified_cspace_test.cpp checks it against the validity checker.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "mamp/core/c_obstacles.h"
#include "mamp/core/rigid_body_workspace.h"
#include "mamp/planners/cspace/cell_key.h"
#include "mamp/planners/cspace/cspace_cache.h"

namespace mamp::planners {

enum class CellClass : std::uint8_t { Empty = 0, Mixed = 1, Full = 2 };

class CertifiedCSpace {
 public:
  /// `cache` may be null (nothing is kept across queries).
  CertifiedCSpace(const RigidBodyWorkspace& workspace, const Se2CellGrid& grid,
                  const std::shared_ptr<CSpaceCache>& cache);

  const Se2CellGrid& grid() const { return grid_; }
  std::uint32_t wordsPerRow() const { return words_; }

  /// Class of a level-0 cell.
  CellClass levelZeroClass(std::uint32_t x, std::uint32_t y, std::uint32_t t) const {
    const std::size_t word = rowIndex(y, t) * words_ + x / 64;
    const std::uint64_t bit = std::uint64_t{1} << (x % 64);
    if (full_[word] & bit) return CellClass::Full;
    return (may_[word] & bit) ? CellClass::Mixed : CellClass::Empty;
  }
  /// Class of any cell; finer cells are computed (and their slices kept for this query).
  CellClass classify(const CellKey& key);

  /// Bit rows of level-0 cells that are not FULL, [theta][y][word], x in bit order.
  std::vector<std::uint64_t> passableRows() const;
  std::size_t rowIndex(std::uint32_t y, std::uint32_t t) const {
    return std::size_t{t} * grid_.cellsY + y;
  }

  struct Stats {
    double seconds = 0.0;       // building or finding the layers and combining them
    unsigned layersBuilt = 0;   // layers rasterised by this query
    unsigned layersReused = 0;  // layers found in the cache
    std::uint64_t fullCells = 0, emptyCells = 0, mixedCells = 0;  // level 0
    std::uint64_t refinedClassifications = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  struct Slices {
    CObstacleSlice obstacles;
    WorkspaceSlice leaving;
  };
  const Slices& slicesFor(const CellKey& key);

  Se2CellGrid grid_;
  std::uint32_t words_ = 0;
  double margin_ = 0.0;
  std::vector<Polygon> bodyPieces_;
  Aabb2 workspace_;
  std::vector<Polygon> obstaclePieces_;  // every piece: fixed and held objects
  std::vector<std::uint64_t> full_, may_;
  std::map<std::pair<unsigned, std::uint32_t>, Slices> slices_;  // (level, theta index)
  Stats stats_;
};

/// The level-0 grid a PotentialField with these cell counts lays over the workspace.
Se2CellGrid se2CellGrid(const Aabb2& workspace, unsigned positionCells, unsigned thetaCells);

}  // namespace mamp::planners
