#include "mamp/planners/nf1.h"

#include <memory>

namespace mamp::planners {

Nf1Field::Nf1Field(const OccupancyBitmap& bitmap, const Vec2& goal)
    : bitmap_(&bitmap),
      stride_(static_cast<std::size_t>(bitmap.width()) + 2),
      framed_(stride_ * (static_cast<std::size_t>(bitmap.height()) + 2), kBlocked) {
  const int w = bitmap.width(), h = bitmap.height();
  // This loop runs for every bitmap cell of every field of every query. So the wave runs on the
  // framed copy, blocked cells marked in the values: a neighbour needs no bounds test and one
  // comparison, and a cell is queued without a branch. The values stay framed: at() reads them.
  for (int j = 0; j < h; ++j) {
    std::uint32_t* row = framed_.data() + static_cast<std::size_t>(j + 1) * stride_ + 1;
    for (int i = 0; i < w; ++i) row[i] = bitmap.blocked(i, j) ? kBlocked : kUnreached;
  }
  const auto start = bitmap.cellOf(goal);
  if (!start) return;
  const int stride = static_cast<int>(stride_);
  // Every cell is queued at most once; the queue needs no initial values.
  const std::unique_ptr<int[]> fifo(new int[framed_.size() + 1]);
  std::uint32_t* value = framed_.data();
  std::size_t head = 0, tail = 0;
  const int seed = (start->second + 1) * stride + start->first + 1;
  value[seed] = 0;  // seeded even when blocked
  fifo[tail++] = seed;
  while (head < tail) {
    const int cell = fifo[head++];
    const std::uint32_t next = value[cell] + 1;
    for (const int n : {cell - 1, cell + 1, cell - stride, cell + stride}) {
      const bool open = value[n] == kUnreached;
      value[n] = open ? next : value[n];
      fifo[tail] = n;
      tail += open;
    }
  }
  maxReached_ = value[fifo[tail - 1]];  // the last cell dequeued is the farthest
}

std::vector<std::uint32_t> Nf1Field::values() const {
  const int w = bitmap_->width(), h = bitmap_->height();
  std::vector<std::uint32_t> out;
  out.reserve(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::uint32_t v = framed_[static_cast<std::size_t>(j + 1) * stride_ + i + 1];
      out.push_back(v >= kBlocked ? kUnreached : v);
    }
  return out;
}

}  // namespace mamp::planners
