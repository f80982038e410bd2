// PotentialField's clearance bubbles on arm grids, in generated scenes with the other arms at
// random configurations: the cells they call valid are those isValid calls valid, every move they
// certify passes the motion validator and a far denser check, and pf finds the same paths with
// them as without, with fewer checks.
#include "clearance_bubbles.h"

#include <gtest/gtest.h>

#include <random>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/planners/cell_validity.h"
#include "mamp/planners/potential_field.h"
#include "support/random_arm_space.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using test::randomArmSpace;

StateGrid armGrid(const ob::SpaceInformationPtr& si, unsigned cells) {
  GridResolution resolution;
  resolution.jointCells = cells;
  return StateGrid(si->getStateSpace(), resolution, {false, false, true});  // as pf: no wrist
}

/// The motion sampled far more densely than the validator's collision step.
bool denselyFree(const ob::SpaceInformationPtr& si, const ob::State* a, const ob::State* b,
                 int samples = 400) {
  ob::ScopedState<> probe(si);
  for (int i = 0; i <= samples; ++i) {
    si->getStateSpace()->interpolate(a, b, static_cast<double>(i) / samples, probe.get());
    if (!si->isValid(probe.get())) return false;
  }
  return true;
}

TEST(ClearanceBubblesProperty, CellsAreValidExactlyWhenIsValidSaysSo) {
  std::mt19937 random(11);
  std::uint64_t certified = 0, checks = 0, cells = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto si = randomArmSpace(seed, random);
    const StateGrid grid = armGrid(si, 48);
    ob::ScopedState<> reference(si), centre(si);
    setArmConfig(reference.get(), {0.0, 0.0, 0.7});
    const auto bubbles = ClearanceBubbles::forGrid(grid, *si, reference.get());
    ASSERT_TRUE(bubbles) << "the arm checker gives a clearance";
    CellValidity validity(grid, *si, reference.get());
    validity.useBubbles(bubbles.get());
    std::vector<std::size_t> order(grid.cellCount());
    for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
    std::shuffle(order.begin(), order.end(), random);
    centre = reference;
    for (const std::size_t cell : order) {
      grid.cellCenter(cell, centre.get());
      ASSERT_EQ(validity.valid(cell), si->isValid(centre.get())) << "seed " << seed;
    }
    certified += validity.certified();
    checks += validity.checks();
    cells += grid.cellCount();
  }
  // Most cells come from another's bubble; without that this test would check nothing new.
  EXPECT_GT(certified, cells / 2);
  EXPECT_LT(checks, cells / 2);
}

TEST(ClearanceBubblesProperty, MovesItCertifiesPassTheMotionValidatorAndADenserCheck) {
  std::mt19937 random(12);
  int certified = 0, refused = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto si = randomArmSpace(seed, random);
    const StateGrid grid = armGrid(si, 48);
    ob::ScopedState<> reference(si), a(si), b(si), exact(si);
    setArmConfig(reference.get(), {0.0, 0.0, -0.4});
    const auto bubbles = ClearanceBubbles::forGrid(grid, *si, reference.get());
    ASSERT_TRUE(bubbles);
    CellValidity validity(grid, *si, reference.get());
    validity.useBubbles(bubbles.get());
    std::uniform_int_distribution<std::size_t> anyCell(0, grid.cellCount() - 1);
    std::uniform_int_distribution<int> steps(1, 6);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int i = 0; i < 400; ++i) {
      // A cell and another up to 6 steps away (through wrapping axes), both valid.
      const std::size_t from = anyCell(random);
      std::size_t to = from;
      for (int s = steps(random); s > 0; --s) {
        const std::size_t next = grid.neighbour(to, random() % grid.directionCount());
        if (next != StateGrid::kNoCell) to = next;
      }
      if (!validity.valid(from) || !validity.valid(to)) continue;
      a = reference;
      b = reference;
      grid.cellCenter(from, a.get());
      grid.cellCenter(to, b.get());
      if (bubbles->motionSurelyFree({a.get(), from}, {b.get(), to})) {
        ++certified;
        ASSERT_TRUE(si->checkMotion(a.get(), b.get())) << "seed " << seed;
        ASSERT_TRUE(denselyFree(si, a.get(), b.get())) << "seed " << seed;
      } else {
        ++refused;
      }
      // From a state that is no centre (as the exact start is) to the cell's centre.
      setArmConfig(exact.get(), {angle(random), angle(random), angle(random)});
      if (!si->isValid(exact.get())) continue;
      const double clearance = bubbles->clearanceOf(exact.get());
      if (bubbles->motionSurelyFree({exact.get(), StateGrid::kNoCell, clearance}, {b.get(), to})) {
        ++certified;
        ASSERT_TRUE(si->checkMotion(exact.get(), b.get())) << "seed " << seed;
        ASSERT_TRUE(denselyFree(si, exact.get(), b.get())) << "seed " << seed;
      }
    }
  }
  EXPECT_GT(certified, 1000);
  EXPECT_GT(refused, 50) << "no move near the other arms was tried";
}

TEST(ClearanceBubbles, WorksOutTheClearanceOfEachEndOnce) {
  // The direct connection and both grid searches ask for the exact start's and goal's
  // clearances: each is worked out once, the same value clearanceOf gives.
  std::mt19937 random(3);
  const auto si = randomArmSpace(1, random);
  const StateGrid grid = armGrid(si, 32);
  ob::ScopedState<> start(si), goal(si), other(si);
  setArmConfig(start.get(), {0.1, 0.2, 0.3});
  setArmConfig(goal.get(), {-0.4, 0.5, 0.0});
  setArmConfig(other.get(), {1.0, -1.0, 0.0});
  const auto bubbles = ClearanceBubbles::forGrid(grid, *si, start.get());
  ASSERT_TRUE(bubbles);
  const double s = bubbles->clearanceOf(start.get()), g = bubbles->clearanceOf(goal.get());
  const std::uint64_t before = bubbles->clearances();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bubbles->endClearance(start.get()), s);
    EXPECT_EQ(bubbles->endClearance(goal.get()), g);
  }
  EXPECT_EQ(bubbles->clearances(), before + 2);
  // A third state is not kept: asked twice, worked out twice.
  bubbles->endClearance(other.get());
  bubbles->endClearance(other.get());
  EXPECT_EQ(bubbles->clearances(), before + 4);
}

TEST(ClearanceBubblesProperty, LongMotionsItCoversPassTheMotionValidatorAndADenserCheck) {
  std::mt19937 random(14);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int covered = 0, refused = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto si = randomArmSpace(seed, random);
    const StateGrid grid = armGrid(si, 48);
    ob::ScopedState<> a(si), b(si);
    setArmConfig(a.get(), {0.0, 0.0, 0.0});
    const auto bubbles = ClearanceBubbles::forGrid(grid, *si, a.get());
    ASSERT_TRUE(bubbles);
    for (int i = 0; i < 60; ++i) {
      setArmConfig(a.get(), {angle(random), angle(random), angle(random)});
      setArmConfig(b.get(), {angle(random), angle(random), angle(random)});
      if (!si->isValid(a.get()) || !si->isValid(b.get())) continue;
      if (bubbles->motionSurelyFree(a.get(), b.get(), 64)) {
        ++covered;
        ASSERT_TRUE(si->checkMotion(a.get(), b.get())) << "seed " << seed;
        ASSERT_TRUE(denselyFree(si, a.get(), b.get(), 4000)) << "seed " << seed;
      } else {
        ++refused;
      }
    }
  }
  EXPECT_GT(covered, 100);
  EXPECT_GT(refused, 50);
}

// Arm B's tip touches arm A's wrist exactly when A stands at the centre of cell (i, j + 1), and
// A's move from (i, j) points straight at it, so the bubble of (i, j) reaches (i, j + 1) within
// rounding. Far from the origin the kinematics round by ulps of the coordinates: the bubbles must
// still leave that cell to the checker. (On a grid this coarse the bound's own slack hides the
// rounding up to about 1e12; without the checker's rounding allowance this fails from 1e13 on.)
TEST(ClearanceBubblesProperty, AContactFarFromTheOriginIsNeverCertified) {
  constexpr unsigned kCells = 256;
  std::mt19937 random(15);
  std::uniform_int_distribution<unsigned> anyCoordinate(0, kCells - 1);
  const double w = 2.0 * kPi / kCells;
  for (const double offset : {0.0, 1e8, 1e10, 1e12, 1e13, 1e14}) {
    int invalid = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const unsigned i = anyCoordinate(random), j = anyCoordinate(random) % (kCells - 1);
      const double q1 = -kPi + (i + 0.5) * w, q2 = -kPi + (j + 1.5) * w;
      const Vec2 elbow{std::cos(q1), std::sin(q1)};
      const Vec2 wrist = elbow + Vec2(std::cos(q1 + q2), std::sin(q1 + q2));
      const Vec2 along{-std::sin(q1 + q2), std::cos(q1 + q2)};  // the wrist's way as q2 grows
      Scene scene;
      scene.name = "far";
      scene.workspace.expand(Vec2(offset - 5, offset - 5));
      scene.workspace.expand(Vec2(offset + 5, offset + 5));
      const double clearance = 0.05, reach = 0.05 + 2 * clearance + 0.05;
      Arm a;
      a.name = "a";
      a.base = Vec2(offset, offset);
      a.link1 = a.link2 = 1.0;
      a.linkWidth = 0.1;
      Arm b = a;
      b.name = "b";
      b.base = a.base + wrist + along * (reach + 2.0);  // b's tip at the contact distance
      scene.arms = {a, b};
      auto geometry = std::make_shared<SceneGeometry>(scene, clearance);
      const std::vector<ArmConfig> arms{{0, 0, 0}, {std::atan2(-along.y(), -along.x()), 0, 0}};
      const auto si = makeArmSpaceInformation(geometry, 0, arms, {});
      const StateGrid grid = armGrid(si, kCells);
      ob::ScopedState<> reference(si), centre(si);
      setArmConfig(reference.get(), {0, 0, 0});
      const auto bubbles = ClearanceBubbles::forGrid(grid, *si, reference.get());
      ASSERT_TRUE(bubbles);
      CellValidity validity(grid, *si, reference.get());
      validity.useBubbles(bubbles.get());
      const std::size_t before = grid.withCoordinate(grid.withCoordinate(0, 0, i), 1, j);
      const std::size_t touching = grid.withCoordinate(before, 1, j + 1);
      validity.valid(before);
      centre = reference;
      grid.cellCenter(touching, centre.get());
      const bool truth = si->isValid(centre.get());
      invalid += !truth;
      ASSERT_EQ(validity.valid(touching), truth) << "offset " << offset << ", trial " << trial;
    }
    EXPECT_GT(invalid, 20) << "offset " << offset << ": the contact was not where it should be";
  }
}

TEST(ClearanceBubblesProperty, PotentialFieldFindsTheSamePathsWithFewerChecks) {
  std::mt19937 random(13);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int solved = 0;
  std::uint64_t checksWith = 0, checksWithout = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto si = randomArmSpace(seed, random);
    ob::ScopedState<> start(si), goal(si);
    do setArmConfig(start.get(), {angle(random), angle(random), angle(random)});
    while (!si->isValid(start.get()));
    do setArmConfig(goal.get(), {angle(random), angle(random), angle(random)});
    while (!si->isValid(goal.get()));
    std::vector<std::vector<double>> paths[2];
    ob::PlannerStatus::StatusType status[2];
    for (const bool bubbles : {true, false}) {
      auto pdef = std::make_shared<ob::ProblemDefinition>(si);
      pdef->setStartAndGoalStates(start.get(), goal.get());
      PotentialField pf(si);
      pf.setProblemDefinition(pdef);
      pf.setDirectConnection(false);
      pf.setClearanceBubbles(bubbles);
      pf.setup();
      status[bubbles] = pf.solve(ob::timedPlannerTerminationCondition(30.0));
      const auto& c = pf.counts();
      (bubbles ? checksWith : checksWithout) += c.validityChecks + c.motionChecks;
      if (!bubbles) {
        EXPECT_EQ(c.cellsCertified + c.motionsCertified, 0u);
      }
      if (status[bubbles] != ob::PlannerStatus::EXACT_SOLUTION) continue;
      auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      for (std::size_t i = 0; i < path.getStateCount(); ++i) {
        std::vector<double> reals;
        si->getStateSpace()->copyToReals(reals, path.getState(i));
        paths[bubbles].push_back(reals);
        if (i > 0) {
          ASSERT_TRUE(si->checkMotion(path.getState(i - 1), path.getState(i)))
              << "seed " << seed << ", segment " << i;
        }
      }
    }
    ASSERT_EQ(status[0], status[1]) << "seed " << seed;
    EXPECT_EQ(paths[0], paths[1]) << "seed " << seed;
    solved += status[1] == ob::PlannerStatus::EXACT_SOLUTION;
  }
  EXPECT_GT(solved, 20);
  EXPECT_LT(checksWith, checksWithout / 2);
}

}  // namespace
}  // namespace mamp::planners
