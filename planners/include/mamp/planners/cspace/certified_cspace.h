// The certified configuration space of one rigid-body query in SE(2): every cell of the grid is
// FULL (every configuration in it collides), EMPTY (every one is collision-free) or MIXED
// (neither is known). Cells are classified two ways, both sound:
//  - one at a time, when the search comes to them (an entry at the top of its open list), against
//    the C-obstacle slice of their size and orientation (regions bucketed by position, so a cell
//    meets only the regions near it);
//  - all level-0 cells at once, by rasterising the slices into bit rows, when a proof needs them:
//    the fixed obstacles' layer and one layer per object held still, found in a CSpaceCache when
//    an earlier query built them.
// docs/planners.md gives the soundness argument; tests/planners/certified_cspace_test.cpp checks
// both ways against the validity checker.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "mamp/core/c_obstacles.h"
#include "mamp/core/rigid_body_workspace.h"
#include "mamp/planners/cspace/cell_key.h"
#include "mamp/planners/cspace/cspace_cache.h"
#include "mamp/planners/cspace/zeroed_bytes.h"

namespace mamp::planners {

enum class CellClass : std::uint8_t { Empty = 0, Mixed = 1, Full = 2 };

class CertifiedCSpace {
 public:
  /// `cache` may be null (nothing is kept across queries).
  CertifiedCSpace(const RigidBodyWorkspace& workspace, const Se2CellGrid& grid,
                  std::shared_ptr<CSpaceCache> cache);
  ~CertifiedCSpace();

  const Se2CellGrid& grid() const { return grid_; }
  /// The order of the body's rotational symmetry (1, 2 or 4, rotationalSymmetryOrder): the
  /// C-obstacle slices repeat after a turn of 2 pi / symmetry.
  unsigned symmetry() const { return symmetry_; }
  /// Distinct theta slices at `level`: slice t + n is slice t (n slices make one period; a
  /// quarter-turn body falls back to its half turns when the quarters do not divide the slices).
  std::uint32_t distinctSlices(unsigned level) const;
  std::uint32_t wordsPerRow() const { return words_; }

  /// Class of a level-0 cell: from the bit rows once rasterised, else classified on its own.
  CellClass levelZeroClass(std::uint32_t x, std::uint32_t y, std::uint32_t t) {
    if (rasterised_) {
      const std::size_t word = rowIndex(y, t) * words_ + x / 64;
      const std::uint64_t bit = std::uint64_t{1} << (x % 64);
      if (full_[word] & bit) return CellClass::Full;
      return (may_[word] & bit) ? CellClass::Mixed : CellClass::Empty;
    }
    std::uint8_t& known = known_[(std::size_t{t} * grid_.cellsY + y) * grid_.cellsX + x];
    if (!known) known = 1 + static_cast<std::uint8_t>(classifyAlone(CellKey::make(0, x, y, t)));
    return static_cast<CellClass>(known - 1);
  }
  /// Class of any cell.
  CellClass classify(const CellKey& key);

  /// Rasterises every level-0 cell (done once); the bit rows replace the one-by-one classes.
  void rasterise();
  bool rasterised() const { return rasterised_; }
  /// Bit rows of level-0 cells that are not FULL, [theta][y][word], x in bit order (rasterised).
  std::vector<std::uint64_t> passableRows() const;
  /// Bit rows of level-0 cells that are not EMPTY, laid out as passableRows (rasterised).
  const std::vector<std::uint64_t>& notEmptyRows() const { return may_; }
  std::size_t rowIndex(std::uint32_t y, std::uint32_t t) const {
    return std::size_t{t} * grid_.cellsY + y;
  }

  struct Stats {
    double seconds = 0.0;       // classifying: slices, cells, rasterising
    unsigned layersBuilt = 0;   // layers rasterised by this query
    unsigned layersReused = 0;  // layers found in the cache
    std::uint64_t fullCells = 0, emptyCells = 0, mixedCells = 0;  // level 0, once rasterised
    std::uint64_t cellsClassified = 0;                            // cells classified one at a time
    unsigned slices = 0;                                          // C-obstacle slices built
  };
  const Stats& stats() const { return stats_; }

 private:
  struct SliceIndex;
  CellClass classifyAlone(const CellKey& key);
  SliceIndex& sliceFor(const CellKey& key);

  Se2CellGrid grid_;
  std::uint32_t words_ = 0;
  double margin_ = 0.0;
  unsigned symmetry_ = 1;
  Aabb2 workspace_;
  std::shared_ptr<CSpaceCache> cache_;
  std::vector<Polygon> bodyPieces_;
  std::vector<Polygon> fixedPieces_;              // the scene's obstacles, decomposed
  std::vector<std::vector<Polygon>> heldPieces_;  // each held object, decomposed
  std::vector<Polygon> allPieces_;                // both
  std::vector<Aabb2> pieceBounds_;                // of allPieces_
  std::uint64_t layerKeyBase_ = 0;                // the body, grid and margin
  ZeroedBytes known_;                             // level 0 one by one: 0 unknown, else 1 + class
  bool rasterised_ = false;
  std::vector<std::uint64_t> full_, may_;
  std::map<unsigned, CObstacleSlicer> slicers_;  // per level
  // [level][theta index]: looked up for every cell classified, so by index rather than by map.
  std::vector<std::vector<std::unique_ptr<SliceIndex>>> slices_;
  Stats stats_;
};

/// The level-0 grid a PotentialField with these cell counts lays over the workspace.
Se2CellGrid se2CellGrid(const Aabb2& workspace, unsigned positionCells, unsigned thetaCells);

}  // namespace mamp::planners
