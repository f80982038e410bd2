#include "mamp/planners/cspace/passable_connectivity.h"

#include <unordered_set>

#include "cspace_bit_rows.h"

namespace mamp::planners {

namespace {

/// Flood fill over bit rows [t][y][word]: 26-connected, theta wrapping, y and x bounded.
class RowFlood {
 public:
  RowFlood(const Se2CellGrid& grid, std::vector<std::uint64_t> passable)
      : ny_(grid.cellsY),
        nt_(grid.cellsTheta),
        words_((grid.cellsX + 63) / 64),
        geometry_{ny_, nt_, words_},
        passable_(std::move(passable)),
        reached_(passable_.size(), 0),
        queued_(std::size_t{ny_} * nt_, 0),
        scratch_(2 * words_) {}

  bool reached(std::uint32_t x, std::uint32_t y, std::uint32_t t) const {
    return (reached_[row(y, t) * words_ + x / 64] >> (x % 64)) & 1u;
  }
  bool passable(std::uint32_t x, std::uint32_t y, std::uint32_t t) const {
    return (passable_[row(y, t) * words_ + x / 64] >> (x % 64)) & 1u;
  }
  /// Marks a passable cell reached; it spreads at the next run().
  void seed(std::uint32_t x, std::uint32_t y, std::uint32_t t) {
    const std::size_t r = row(y, t);
    std::uint64_t& word = reached_[r * words_ + x / 64];
    const std::uint64_t bit = std::uint64_t{1} << (x % 64);
    if (!(passable_[r * words_ + x / 64] & bit) || (word & bit)) return;
    word |= bit;
    enqueueAround(y, t);
  }
  /// Spreads until nothing changes; false when `ptc` stopped it.
  bool run(const ompl::base::PlannerTerminationCondition& ptc) {
    std::size_t sinceCheck = 0;
    // First in, first out: a row waits while its neighbours grow, and is then updated once.
    for (; head_ < queue_.size(); ++head_) {
      if (++sinceCheck == 1024) {
        sinceCheck = 0;
        if (ptc) return false;
      }
      const std::size_t r = queue_[head_];
      queued_[r] = 0;
      ++updates_;
      update(static_cast<std::uint32_t>(r % ny_), static_cast<std::uint32_t>(r / ny_));
    }
    queue_.clear();
    head_ = 0;
    return true;
  }

 private:
  std::size_t row(std::uint32_t y, std::uint32_t t) const { return geometry_.row(y, t); }

  void enqueueAround(std::uint32_t y, std::uint32_t t) {
    geometry_.forRowsAround(row(y, t), [&](std::size_t r) {
      if (!queued_[r]) {
        queued_[r] = 1;
        queue_.push_back(r);
      }
    });
  }

  void update(std::uint32_t y, std::uint32_t t) {
    const std::size_t r = row(y, t);
    const std::uint64_t* free = &passable_[r * words_];
    std::uint64_t* seeds = scratch_.data();
    std::fill(seeds, seeds + words_, 0);
    // Cells of this row touching a reached cell of the rows around it (x - 1 .. x + 1).
    geometry_.forRowsAround(r, [&](std::size_t nr) {
      const std::uint64_t* other = &reached_[nr * words_];
      for (std::uint32_t w = 0; w < words_; ++w) seeds[w] |= geometry_.dilatedWord(other, w);
    });
    bool grew = false;
    for (std::uint32_t w = 0; w < words_; ++w) {
      seeds[w] &= free[w];
      if (seeds[w] & ~reached_[r * words_ + w]) grew = true;
    }
    if (!grew) return;
    fillAlongRow(seeds, free);
    std::uint64_t* out = &reached_[r * words_];
    for (std::uint32_t w = 0; w < words_; ++w) out[w] |= seeds[w];
    enqueueAround(y, t);
  }

  /// Grows `seeds` through the runs of `free` bits that contain them: an occluded fill upwards
  /// (carrying into the next word), then downwards. Seeds must be free.
  void fillAlongRow(std::uint64_t* seeds, const std::uint64_t* free) const {
    for (std::uint32_t w = 0; w < words_; ++w) {
      std::uint64_t g = seeds[w], p = free[w];
      if (w > 0 && (seeds[w - 1] >> 63) && (p & 1u)) g |= 1u;
      for (unsigned shift = 1; shift < 64; shift *= 2) {
        g |= p & (g << shift);
        p &= p << shift;
      }
      seeds[w] = g;
    }
    for (std::uint32_t w = words_; w-- > 0;) {
      std::uint64_t g = seeds[w], p = free[w];
      if (w + 1 < words_ && (seeds[w + 1] & 1u) && (p >> 63)) g |= std::uint64_t{1} << 63;
      for (unsigned shift = 1; shift < 64; shift *= 2) {
        g |= p & (g >> shift);
        p &= p >> shift;
      }
      seeds[w] = g;
    }
  }

  std::uint32_t ny_, nt_, words_;
  CSpaceBitRows geometry_;
  std::vector<std::uint64_t> passable_;
  std::vector<std::uint64_t> reached_;
  std::vector<std::uint8_t> queued_;
  std::vector<std::size_t> queue_;
  std::size_t head_ = 0;

 public:
  std::uint64_t updates_ = 0;
  mutable std::vector<std::uint64_t> scratch_;
};

}  // namespace

Connectivity passableConnectivity(const CertifiedCSpace& space, const CellTree& tree,
                                  const CellKey& start, const CellKey& goal,
                                  const ompl::base::PlannerTerminationCondition& ptc) {
  // Split level-0 cells are walked through their leaves, not flooded.
  std::vector<std::uint64_t> passable = space.passableRows();
  const std::uint32_t words = space.wordsPerRow();
  for (const CellKey& root : tree.splitRoots())
    passable[space.rowIndex(root.y(), root.t()) * words + root.x() / 64] &=
        ~(std::uint64_t{1} << (root.x() % 64));
  RowFlood flood(space.grid(), std::move(passable));

  std::unordered_set<CellKey, CellKeyHash> reachedLeaves;
  std::vector<CellKey> queue;
  auto reach = [&](const CellKey& leaf) {
    if (leaf.level() == 0) {
      flood.seed(leaf.x(), leaf.y(), leaf.t());
      return;
    }
    if (tree.childClass(leaf) == CellClass::Full || !reachedLeaves.insert(leaf).second) return;
    queue.push_back(leaf);
  };
  auto isReached = [&](const CellKey& leaf) {
    return leaf.level() == 0 ? flood.reached(leaf.x(), leaf.y(), leaf.t())
                             : reachedLeaves.count(leaf) > 0;
  };
  reach(start);
  for (;;) {
    if (!flood.run(ptc)) return Connectivity::Interrupted;
    if (isReached(goal)) return Connectivity::Connected;
    // Leaves of split cells touching what the flood reached, then everything they lead to.
    for (const CellKey& root : tree.splitRoots())
      tree.forEachLeafBelow(root, [&](const CellKey& leaf) {
        if (reachedLeaves.count(leaf) || tree.childClass(leaf) == CellClass::Full) return;
        bool touches = false;
        tree.forEachNeighbour(leaf, [&](const CellKey& n) {
          touches = touches || (n.level() == 0 && flood.reached(n.x(), n.y(), n.t()));
        });
        if (touches) reach(leaf);
      });
    if (queue.empty())
      return isReached(goal) ? Connectivity::Connected : Connectivity::Disconnected;
    bool seeded = false;
    while (!queue.empty()) {
      if (ptc) return Connectivity::Interrupted;
      const CellKey leaf = queue.back();
      queue.pop_back();
      tree.forEachNeighbour(leaf, [&](const CellKey& n) {
        if (n.level() == 0) {
          if (!flood.reached(n.x(), n.y(), n.t()) && flood.passable(n.x(), n.y(), n.t())) {
            flood.seed(n.x(), n.y(), n.t());
            seeded = true;
          }
        } else {
          reach(n);
        }
      });
    }
    if (isReached(goal)) return Connectivity::Connected;
    if (!seeded) return Connectivity::Disconnected;
  }
}

}  // namespace mamp::planners
