#include "mamp/planners/nf1.h"

#include <vector>

namespace mamp::planners {

Nf1Field::Nf1Field(const OccupancyBitmap& bitmap, const Vec2& goal)
    : bitmap_(&bitmap),
      values_(static_cast<std::size_t>(bitmap.width()) * bitmap.height(), kUnreached) {
  const auto start = bitmap.cellIndexOf(goal);
  if (!start) return;
  const int w = bitmap.width(), h = bitmap.height();
  // This loop runs for every bitmap cell of every field of every query. So the wave runs on a
  // copy framed by blocked cells, with blocked cells marked in the values: a neighbour needs no
  // bounds test and one comparison, and a cell is queued without a branch.
  constexpr std::uint32_t kBlocked = kUnreached - 1;
  const int stride = w + 2;
  std::vector<std::uint32_t> framed(static_cast<std::size_t>(stride) * (h + 2), kBlocked);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      framed[static_cast<std::size_t>((j + 1) * stride + i + 1)] =
          bitmap.blocked(i, j) ? kBlocked : kUnreached;
  std::vector<int> queue(framed.size() + 1);
  std::uint32_t* value = framed.data();
  int* const fifo = queue.data();
  std::size_t head = 0, tail = 0;
  const int seed = (*start / w + 1) * stride + *start % w + 1;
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
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::uint32_t v = framed[static_cast<std::size_t>((j + 1) * stride + i + 1)];
      values_[static_cast<std::size_t>(j * w + i)] = v == kBlocked ? kUnreached : v;
    }
}

}  // namespace mamp::planners
