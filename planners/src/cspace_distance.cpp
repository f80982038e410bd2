#include "mamp/planners/cspace/cspace_distance.h"

#include <algorithm>

namespace mamp::planners {

// The wave moves a row of bits at a time (x along the bits, rows by y and theta, as the
// rasterised space stores them): the next wave is the current one dilated by one cell in x, then
// spread to the nine rows around, less what is FULL or already reached.
CSpaceDistance::CSpaceDistance(const CertifiedCSpace& space, const CellKey& goal,
                               const ompl::base::PlannerTerminationCondition& ptc)
    : nx_(space.grid().cellsX), ny_(space.grid().cellsY), nt_(space.grid().cellsTheta) {
  const std::vector<std::uint64_t> passable = space.passableRows();  // [t][y][word]
  const std::size_t words = space.wordsPerRow();
  const std::size_t rows = std::size_t{ny_} * nt_;
  steps_.assign(std::size_t{nx_} * rows, kUnreached);
  const CellKey root = goal.root();
  const std::size_t goalRow = std::size_t{root.t()} * ny_ + root.y();
  const std::uint64_t goalBit = std::uint64_t{1} << (root.x() % 64);
  if (!(passable[goalRow * words + root.x() / 64] & goalBit)) {
    complete_ = true;
    return;
  }
  std::vector<std::uint64_t> reached(passable.size(), 0), front(passable.size(), 0),
      next(passable.size(), 0), dilated(words);
  std::vector<std::uint8_t> touched(rows, 0);
  std::vector<std::size_t> active(1, goalRow), nextRows;
  reached[goalRow * words + root.x() / 64] = front[goalRow * words + root.x() / 64] = goalBit;
  steps_[goalRow * nx_ + root.x()] = 0;
  reached_ = 1;
  for (std::uint32_t wave = 1; !active.empty(); ++wave) {
    if (wave == kUnreached || ptc) return;  // too far to count in two bytes, or stopped
    nextRows.clear();
    for (const std::size_t r : active) {
      const std::uint64_t* f = &front[r * words];
      for (std::size_t w = 0; w < words; ++w) {
        std::uint64_t v = f[w] | (f[w] << 1) | (f[w] >> 1);
        if (w > 0) v |= f[w - 1] >> 63;
        if (w + 1 < words) v |= f[w + 1] << 63;
        dilated[w] = v;
      }
      const auto y = static_cast<std::uint32_t>(r % ny_), t = static_cast<std::uint32_t>(r / ny_);
      for (int dt = -1; dt <= 1; ++dt) {
        const std::uint32_t tt = dt < 0 ? (t + nt_ - 1) % nt_ : dt > 0 ? (t + 1) % nt_ : t;
        for (int dy = -1; dy <= 1; ++dy) {
          const std::int64_t yy = std::int64_t{y} + dy;
          if (yy < 0 || yy >= ny_) continue;
          const std::size_t nr = std::size_t{tt} * ny_ + static_cast<std::size_t>(yy);
          if (!touched[nr]) {
            touched[nr] = 1;
            nextRows.push_back(nr);
          }
          std::uint64_t* n = &next[nr * words];
          for (std::size_t w = 0; w < words; ++w) n[w] |= dilated[w];
        }
      }
    }
    for (const std::size_t r : active) std::fill_n(&front[r * words], words, 0);
    active.clear();
    for (const std::size_t r : nextRows) {
      touched[r] = 0;
      bool grew = false;
      for (std::size_t w = 0; w < words; ++w) {
        const std::size_t i = r * words + w;
        std::uint64_t bits = next[i] & passable[i] & ~reached[i];
        next[i] = 0;
        if (!bits) continue;
        grew = true;
        reached[i] |= bits;
        front[i] = bits;
        for (; bits; bits &= bits - 1) {
          const auto x = static_cast<std::size_t>(w * 64 + __builtin_ctzll(bits));
          steps_[r * nx_ + x] = static_cast<std::uint16_t>(wave);
          ++reached_;
        }
      }
      if (grew) active.push_back(r);
    }
  }
  complete_ = true;
}

}  // namespace mamp::planners
