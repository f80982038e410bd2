#include "mamp/planners/nf1.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <random>

namespace mamp::planners {
namespace {

TEST(Nf1Field, HoldsL1DistancesAroundObstacles) {
  OccupancyBitmap bitmap({{0, 0}, {10, 10}}, 10, 10);
  // A wall at x in [5, 6) from y = 0 to 8: the goal side is reached around its top.
  bitmap.rasterizeConvex({{{5.1, 0.0}, {5.9, 0.0}, {5.9, 7.9}, {5.1, 7.9}}});
  const Nf1Field field(bitmap, {8.5, 0.5});
  EXPECT_EQ(field.at({8.5, 0.5}), 0u);
  EXPECT_EQ(field.at({9.5, 0.5}), 1u);
  EXPECT_EQ(field.at({8.5, 3.5}), 3u);
  EXPECT_EQ(field.at({5.5, 3.5}), Nf1Field::kUnreached);  // inside the wall
  // Opposite side: up 8 rows, across 4 columns, down 8 rows.
  EXPECT_EQ(field.at({4.5, 0.5}), 8u + 4u + 8u);
  EXPECT_EQ(field.at({-1.0, 0.5}), Nf1Field::kUnreached);  // outside the bitmap
  EXPECT_EQ(field.maxReached(), field.at({0.5, 0.5}));
}

TEST(Nf1Field, LeavesSealedRegionsUnreached) {
  OccupancyBitmap bitmap({{0, 0}, {10, 10}}, 10, 10);
  bitmap.rasterizeConvex({{{3.1, 0.0}, {3.9, 0.0}, {3.9, 10.0}, {3.1, 10.0}}});
  const Nf1Field field(bitmap, {8.5, 5.5});
  EXPECT_EQ(field.at({1.5, 5.5}), Nf1Field::kUnreached);
  EXPECT_NE(field.at({4.5, 5.5}), Nf1Field::kUnreached);
}

/// The plain breadth-first search the field must agree with, cell by cell.
std::vector<std::uint32_t> referenceDistances(const OccupancyBitmap& bitmap, int seedI, int seedJ) {
  const int w = bitmap.width(), h = bitmap.height();
  std::vector<std::uint32_t> distance(static_cast<std::size_t>(w) * h, Nf1Field::kUnreached);
  std::deque<std::pair<int, int>> queue{{seedI, seedJ}};
  distance[static_cast<std::size_t>(seedJ) * w + seedI] = 0;
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    const std::uint32_t next = distance[static_cast<std::size_t>(j) * w + i] + 1;
    const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& step : steps) {
      const int ni = i + step[0], nj = j + step[1];
      if (ni < 0 || nj < 0 || ni >= w || nj >= h || bitmap.blocked(ni, nj)) continue;
      std::uint32_t& d = distance[static_cast<std::size_t>(nj) * w + ni];
      if (d != Nf1Field::kUnreached) continue;
      d = next;
      queue.emplace_back(ni, nj);
    }
  }
  return distance;
}

// The wave runs on a framed copy with no bounds tests: narrow and wide bitmaps, every density
// with every width, and seeds in blocked cells must all give the plain search's distances.
TEST(Nf1Field, AgreesWithABreadthFirstSearchOnRandomBitmaps) {
  std::mt19937 rng(20261217);
  const int widths[] = {1, 2, 7, 63, 64, 65, 100, 128, 129, 200};
  for (int trial = 0; trial < 200; ++trial) {
    const int w = widths[trial % 10];
    const int h = 1 + static_cast<int>(rng() % 90);
    OccupancyBitmap bitmap({{0, 0}, {static_cast<double>(w), static_cast<double>(h)}}, w, h);
    const double density = 0.05 * static_cast<double>(trial / 10 % 12);
    std::bernoulli_distribution blocked(density);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        if (blocked(rng)) bitmap.block(i, j);
    const int si = static_cast<int>(rng() % static_cast<unsigned>(w));
    const int sj = static_cast<int>(rng() % static_cast<unsigned>(h));
    const Nf1Field field(bitmap, {si + 0.5, sj + 0.5});
    const std::vector<std::uint32_t> expected = referenceDistances(bitmap, si, sj);
    ASSERT_EQ(field.values(), expected) << "trial " << trial << ", " << w << " x " << h;
    std::uint32_t farthest = 0;
    for (std::uint32_t d : expected)
      if (d != Nf1Field::kUnreached) farthest = std::max(farthest, d);
    EXPECT_EQ(field.maxReached(), farthest) << "trial " << trial;
  }
}

}  // namespace
}  // namespace mamp::planners
