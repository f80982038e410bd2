#include "mamp/planners/nf1.h"

namespace mamp::planners {

Nf1Field::Nf1Field(const OccupancyBitmap& bitmap, const Vec2& goal)
    : bitmap_(&bitmap),
      values_(static_cast<std::size_t>(bitmap.width()) * bitmap.height(), kUnreached) {
  const auto start = bitmap.cellIndexOf(goal);
  if (!start) return;
  const int w = bitmap.width(), h = bitmap.height();
  std::vector<int> frontier{*start}, next;
  frontier.reserve(static_cast<std::size_t>(w + h) * 4);
  values_[*start] = 0;
  for (std::uint32_t distance = 1; !frontier.empty(); ++distance) {
    next.clear();
    for (int cell : frontier) {
      const int i = cell % w, j = cell / w;
      const int candidates[4] = {i > 0 ? cell - 1 : -1, i + 1 < w ? cell + 1 : -1,
                                 j > 0 ? cell - w : -1, j + 1 < h ? cell + w : -1};
      for (int n : candidates) {
        if (n < 0 || values_[n] != kUnreached || bitmap.blocked(n % w, n / w)) continue;
        values_[n] = distance;
        next.push_back(n);
      }
    }
    if (!next.empty()) maxReached_ = distance;
    frontier.swap(next);
  }
}

}  // namespace mamp::planners
