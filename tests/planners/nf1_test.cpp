#include "mamp/planners/nf1.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mamp::planners
