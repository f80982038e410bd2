#include "mamp/planners/state_grid.h"

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "mamp/core/arm_space.h"
#include "mamp/core/object_space.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;

TEST(StateGrid, DiscretisesSE2IntoXYThetaWithWrappingTheta) {
  auto space = makeObjectStateSpace({{0, 0}, {20, 10}});
  const StateGrid grid(space, {40, 16, 8});
  ASSERT_EQ(grid.dimension(), 3u);
  EXPECT_EQ(grid.cellCount(), 40u * 40u * 16u);
  EXPECT_FALSE(grid.axes()[0].wraps);
  EXPECT_FALSE(grid.axes()[1].wraps);
  EXPECT_TRUE(grid.axes()[2].wraps);
  EXPECT_EQ(grid.axes()[2].cells, 16u);
  ob::ScopedState<> state(space);
  setPose(state.get(), {10.3, 2.2, 3.0});
  const std::size_t cell = grid.cellOf(state.get());
  grid.cellCenter(cell, state.get());
  const Pose2 center = poseOf(state.get());
  EXPECT_NEAR(center.x, 10.25, 1e-12);  // cells are 0.5 x 0.25
  EXPECT_NEAR(center.y, 2.125, 1e-12);
  EXPECT_LT(std::abs(angleDifference(center.theta, 3.0)), kTwoPi / 16 / 2 + 1e-12);
  EXPECT_EQ(grid.cellOf(state.get()), cell);  // the centre lies in its own cell
}

TEST(StateGrid, NeighboursStepOneAxisAndWrapOnlyAngles) {
  auto space = makeObjectStateSpace({{0, 0}, {4, 4}});
  const StateGrid grid(space, {4, 8, 8});
  ob::ScopedState<> state(space);
  setPose(state.get(), {0.5, 0.5, -3.1});  // corner cell, first theta cell
  const std::size_t corner = grid.cellOf(state.get());
  EXPECT_EQ(grid.neighbour(corner, 0), StateGrid::kNoCell);  // x below 0
  EXPECT_EQ(grid.neighbour(corner, 2), StateGrid::kNoCell);  // y below 0
  const std::size_t wrapped = grid.neighbour(corner, 4);     // theta down wraps to the last cell
  ASSERT_NE(wrapped, StateGrid::kNoCell);
  grid.cellCenter(wrapped, state.get());
  EXPECT_GT(poseOf(state.get()).theta, 2.5);
  for (unsigned d = 0; d < grid.directionCount(); ++d) {
    const std::size_t n = grid.neighbour(corner, d);
    if (n == StateGrid::kNoCell) continue;
    EXPECT_EQ(grid.neighbour(n, StateGrid::opposite(d)), corner);
    EXPECT_TRUE(grid.adjacentOrSame(n, corner));
  }
  setPose(state.get(), {3.5, 3.5, 0.0});
  EXPECT_FALSE(grid.adjacentOrSame(corner, grid.cellOf(state.get())));
}

TEST(StateGrid, ArmSpacesGetOneWrappingAxisPerJoint) {
  Arm arm;
  arm.link1 = arm.link2 = 1.0;
  arm.linkWidth = 0.1;
  auto space = std::make_shared<ArmStateSpace>(arm);
  const StateGrid grid(space, {128, 64, 32});
  ASSERT_EQ(grid.dimension(), 3u);
  for (const auto& axis : grid.axes()) {
    EXPECT_TRUE(axis.wraps);
    EXPECT_EQ(axis.cells, 32u);
  }
}

TEST(StateGrid, PlainRealVectorSpacesWork) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  space->setBounds(-1.0, 1.0);
  const StateGrid grid(space, {10, 4, 4});
  EXPECT_EQ(grid.cellCount(), 10000u);
}

}  // namespace
}  // namespace mamp::planners
