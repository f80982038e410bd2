#include "mamp/planners/nf1.h"

namespace mamp::planners {

Nf1Field::Nf1Field(const OccupancyBitmap& bitmap, const Vec2& goal)
    : bitmap_(&bitmap),
      values_(static_cast<std::size_t>(bitmap.width()) * bitmap.height(), kUnreached) {
  const auto start = bitmap.cellIndexOf(goal);
  if (!start) return;
  const int w = bitmap.width(), h = bitmap.height();
  // One first-in first-out queue of cells, in distance order, on raw storage: this loop runs
  // for every bitmap cell of every field of every query. The neighbours' coordinates follow from
  // the cell's (one division per cell, none per neighbour).
  std::vector<int> queue(values_.size());
  std::uint32_t* value = values_.data();
  int* const fifo = queue.data();
  std::size_t head = 0, tail = 0;
  value[*start] = 0;
  fifo[tail++] = *start;
  while (head < tail) {
    const int cell = fifo[head++];
    const std::uint32_t next = value[cell] + 1;
    const int j = cell / w, i = cell - j * w;
    const auto visit = [&](int n, int ni, int nj) {
      if (value[n] != kUnreached || bitmap.blocked(ni, nj)) return;
      value[n] = next;
      fifo[tail++] = n;
    };
    if (i > 0) visit(cell - 1, i - 1, j);
    if (i + 1 < w) visit(cell + 1, i + 1, j);
    if (j > 0) visit(cell - w, i, j - 1);
    if (j + 1 < h) visit(cell + w, i, j + 1);
  }
  maxReached_ = value[fifo[tail - 1]];  // the last cell dequeued is the farthest
}

}  // namespace mamp::planners
