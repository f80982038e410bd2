#include "mamp/planners/cspace/cspace_distance.h"

#include <algorithm>

#include "cspace_bit_rows.h"

namespace mamp::planners {

// Dial's algorithm with the costs 1 and 2, a row of bits at a time (x along the bits, rows by y
// and theta, as the rasterised space stores them): the cells the current wave touches (the wave
// dilated by one cell in x, spread to the nine rows around) join the next wave if EMPTY, the one
// after if MIXED.
CSpaceDistance::CSpaceDistance(const CertifiedCSpace& space, const CellKey& goal,
                               const ompl::base::PlannerTerminationCondition& ptc)
    : nx_(space.grid().cellsX), ny_(space.grid().cellsY), nt_(space.grid().cellsTheta) {
  const std::vector<std::uint64_t> passable = space.passableRows();  // [t][y][word]
  const std::vector<std::uint64_t>& notEmpty = space.notEmptyRows();
  const std::size_t words = space.wordsPerRow();
  const CSpaceBitRows geometry{ny_, nt_, words};
  const std::size_t rows = std::size_t{ny_} * nt_;
  steps_.assign(std::size_t{nx_} * rows, kUnreached);
  const CellKey root = goal.root();
  const std::size_t goalRow = std::size_t{root.t()} * ny_ + root.y();
  const std::uint64_t goalBit = std::uint64_t{1} << (root.x() % 64);
  if (!(passable[goalRow * words + root.x() / 64] & goalBit)) {
    complete_ = true;
    return;
  }
  const std::size_t size = passable.size();
  // `due` holds two waves' MIXED cells, this wave's and the next's, in alternating halves.
  std::vector<std::uint64_t> reached(size, 0), front(size, 0), touchedBits(size, 0),
      due(2 * size, 0), dilated(words);
  std::vector<std::uint8_t> touched(rows, 0), inFront(rows, 0), dueNextRow(rows, 0);
  std::vector<std::size_t> active(1, goalRow), touchedRows, dueNowRows, dueNextRows, nextActive;
  reached[goalRow * words + root.x() / 64] = front[goalRow * words + root.x() / 64] = goalBit;
  inFront[goalRow] = 1;
  steps_[goalRow * nx_ + root.x()] = 0;
  reached_ = 1;
  auto enter = [&](std::size_t r, std::size_t w, std::uint64_t bits, std::uint32_t wave) {
    reached[r * words + w] |= bits;
    front[r * words + w] |= bits;
    if (!inFront[r]) {
      inFront[r] = 1;
      nextActive.push_back(r);
    }
    for (; bits; bits &= bits - 1) {
      steps_[r * nx_ + w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))] =
          static_cast<std::uint16_t>(wave);
      ++reached_;
    }
  };
  for (std::uint32_t wave = 1; !active.empty() || !dueNowRows.empty(); ++wave) {
    if (wave == kUnreached || ptc) return;  // too far to count in two bytes, or stopped
    const std::size_t dueNow = (wave % 2) * size, dueNext = size - dueNow;
    touchedRows.clear();
    for (const std::size_t r : active) {
      for (std::size_t w = 0; w < words; ++w)
        dilated[w] = geometry.dilatedWord(&front[r * words], w);
      geometry.forRowsAround(r, [&](std::size_t nr) {
        if (!touched[nr]) {
          touched[nr] = 1;
          touchedRows.push_back(nr);
        }
        for (std::size_t w = 0; w < words; ++w) touchedBits[nr * words + w] |= dilated[w];
      });
    }
    for (const std::size_t r : active) {
      for (std::size_t w = 0; w < words; ++w) front[r * words + w] = 0;
      inFront[r] = 0;
    }
    nextActive.clear();
    for (const std::size_t r : touchedRows) {
      touched[r] = 0;
      for (std::size_t w = 0; w < words; ++w) {
        const std::size_t i = r * words + w;
        const std::uint64_t bits = touchedBits[i] & passable[i] & ~reached[i];
        touchedBits[i] = 0;
        if (const std::uint64_t empty = bits & ~notEmpty[i]) enter(r, w, empty, wave);
        if (const std::uint64_t mixed = bits & notEmpty[i]) {
          due[dueNext + i] |= mixed;
          if (!dueNextRow[r]) {
            dueNextRow[r] = 1;
            dueNextRows.push_back(r);
          }
        }
      }
    }
    // MIXED cells touched by the wave before: one step dearer.
    for (const std::size_t r : dueNowRows)
      for (std::size_t w = 0; w < words; ++w) {
        const std::size_t i = r * words + w;
        const std::uint64_t bits = due[dueNow + i] & ~reached[i];
        due[dueNow + i] = 0;
        if (bits) enter(r, w, bits, wave);
      }
    dueNowRows.swap(dueNextRows);
    dueNextRows.clear();
    for (const std::size_t r : dueNowRows) dueNextRow[r] = 0;
    active.swap(nextActive);
  }
  complete_ = true;
}

}  // namespace mamp::planners
