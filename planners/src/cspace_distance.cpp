#include "mamp/planners/cspace/cspace_distance.h"

#include <algorithm>

#include "cspace_bit_rows.h"

namespace mamp::planners {

// Dial's algorithm with the costs 1 and 2, on the rasterised space's bit rows (x along the bits,
// a theta slice of rows by y): the cells the current wave touches (the wave dilated by one cell in
// x, then in y, then in theta) join the next wave if EMPTY, the one after if MIXED. The dilation
// is separable and runs over whole slices, skipping the slices the wave has not reached: a few
// word operations a row, where visiting the nine rows around each row of the wave cost nine.
CSpaceDistance::CSpaceDistance(const CertifiedCSpace& space, const CellKey& goal,
                               const ompl::base::PlannerTerminationCondition& ptc)
    : nx_(space.grid().cellsX), ny_(space.grid().cellsY), nt_(space.grid().cellsTheta) {
  const std::vector<std::uint64_t> passable = space.passableRows();  // [t][y][word]
  const std::vector<std::uint64_t>& notEmpty = space.notEmptyRows();
  const std::size_t words = space.wordsPerRow();
  const CSpaceBitRows geometry{ny_, nt_, words};
  const std::size_t sliceWords = std::size_t{ny_} * words;
  steps_.assign(std::size_t{nx_} * ny_ * nt_, kUnreached);
  const CellKey root = goal.root();
  const std::size_t goalWord = geometry.row(root.y(), root.t()) * words + root.x() / 64;
  const std::uint64_t goalBit = std::uint64_t{1} << (root.x() % 64);
  if (!(passable[goalWord] & goalBit)) {
    complete_ = true;
    return;
  }
  const std::size_t size = passable.size();
  // Per slice: whether its part of the front (or of the MIXED cells due) has any bit set.
  std::vector<std::uint64_t> reached(size, 0), front(size, 0), nextFront(size, 0), spread(size, 0),
      dueNow(size, 0), dueNext(size, 0), dilatedRows(sliceWords, 0), noSpread(sliceWords, 0);
  std::vector<std::uint8_t> frontIn(nt_, 0), nextFrontIn(nt_, 0), dueNowIn(nt_, 0),
      dueNextIn(nt_, 0);
  reached[goalWord] = front[goalWord] = goalBit;
  frontIn[root.t()] = 1;
  steps_[geometry.row(root.y(), root.t()) * nx_ + root.x()] = 0;
  reached_ = 1;
  auto enter = [&](std::size_t i, std::uint64_t bits, std::uint32_t wave) {
    reached[i] |= bits;
    nextFront[i] |= bits;
    const std::size_t firstCell = (i / words) * nx_ + (i % words) * 64;
    for (; bits; bits &= bits - 1) {
      steps_[firstCell + static_cast<std::size_t>(__builtin_ctzll(bits))] =
          static_cast<std::uint16_t>(wave);
      ++reached_;
    }
  };
  auto before = [&](std::uint32_t t) { return (t + nt_ - 1) % nt_; };
  auto after = [&](std::uint32_t t) { return (t + 1) % nt_; };
  for (std::uint32_t wave = 1;; ++wave) {
    const bool anyFront = std::find(frontIn.begin(), frontIn.end(), 1) != frontIn.end();
    const bool anyDue = std::find(dueNowIn.begin(), dueNowIn.end(), 1) != dueNowIn.end();
    if (!anyFront && !anyDue) break;
    if (wave == kUnreached || ptc) return;  // too far to count in two bytes, or stopped
    // The front dilated in x, then in y, slice by slice (whole rows of words, no branches).
    for (std::uint32_t t = 0; t < nt_; ++t) {
      if (!frontIn[t]) continue;
      const std::uint64_t* rows = &front[t * sliceWords];
      std::uint64_t* d = dilatedRows.data();
      if (words == 1) {
        for (std::size_t r = 0; r < ny_; ++r) d[r] = rows[r] | (rows[r] << 1) | (rows[r] >> 1);
      } else {
        for (std::size_t r = 0; r < ny_; ++r)
          for (std::size_t w = 0; w < words; ++w)
            d[r * words + w] = geometry.dilatedWord(rows + r * words, w);
      }
      std::uint64_t* out = &spread[t * sliceWords];
      const std::size_t last = sliceWords - words;
      for (std::size_t k = 0; k < words; ++k) out[k] = d[k] | (ny_ > 1 ? d[k + words] : 0);
      for (std::size_t k = words; k < last; ++k) out[k] = d[k - words] | d[k] | d[k + words];
      if (ny_ > 1)
        for (std::size_t k = last; k < sliceWords; ++k) out[k] = d[k - words] | d[k];
    }
    // Then in theta: the cells touched, EMPTY ones entering now, MIXED ones due next wave.
    for (std::uint32_t t = 0; t < nt_; ++t) {
      const std::uint32_t low = before(t), high = after(t);
      if (!frontIn[low] && !frontIn[t] && !frontIn[high]) continue;
      auto spreadOf = [&](std::uint32_t s) {
        return frontIn[s] ? &spread[s * sliceWords] : noSpread.data();
      };
      const std::uint64_t *a = spreadOf(low), *b = spreadOf(t), *c = spreadOf(high);
      const std::size_t offset = t * sliceWords;
      const std::uint64_t* open = &passable[offset];
      const std::uint64_t* done = &reached[offset];
      for (std::size_t k = 0; k < sliceWords; ++k) {
        const std::uint64_t bits = (a[k] | b[k] | c[k]) & open[k] & ~done[k];
        if (!bits) continue;
        const std::size_t i = offset + k;
        if (const std::uint64_t empty = bits & ~notEmpty[i]) {
          enter(i, empty, wave);
          nextFrontIn[t] = 1;
        }
        if (const std::uint64_t mixed = bits & notEmpty[i]) {
          dueNext[i] |= mixed;
          dueNextIn[t] = 1;
        }
      }
    }
    // MIXED cells touched by the wave before: one step dearer.
    for (std::uint32_t t = 0; t < nt_; ++t) {
      if (!dueNowIn[t]) continue;
      dueNowIn[t] = 0;
      for (std::size_t i = t * sliceWords; i < (t + 1) * sliceWords; ++i) {
        const std::uint64_t bits = dueNow[i] & ~reached[i];
        dueNow[i] = 0;
        if (bits) {
          enter(i, bits, wave);
          nextFrontIn[t] = 1;
        }
      }
    }
    for (std::uint32_t t = 0; t < nt_; ++t)
      if (frontIn[t]) std::fill_n(&front[t * sliceWords], sliceWords, 0);
    front.swap(nextFront);
    frontIn.swap(nextFrontIn);
    std::fill(nextFrontIn.begin(), nextFrontIn.end(), 0);
    dueNow.swap(dueNext);
    dueNowIn.swap(dueNextIn);
  }
  complete_ = true;
}

}  // namespace mamp::planners
