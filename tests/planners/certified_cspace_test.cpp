// The certified C-space against the validity checker it certifies: on random worlds (convex and
// non-convex obstacles, objects held still, bodies of several shapes, grids of several sizes),
// no configuration inside a FULL cell is valid and none inside an EMPTY cell is invalid, at level
// 0 and in refined cells, at the cells' interiors and on their boundaries and corners.
#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <optional>
#include <queue>
#include <random>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/planners/cspace/certified_cspace.h"
#include "mamp/planners/cspace/cspace_distance.h"
#include "mamp/planners/potential_field.h"
#include "mamp/planners/time_scale.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;

Polygon randomConvex(std::mt19937& rng, const Vec2& centre, double size) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int sides = 3 + static_cast<int>(unit(rng) * 5);
  const double rx = size * (0.3 + unit(rng)), ry = size * (0.3 + unit(rng));
  const double turn = kTwoPi * unit(rng);
  std::vector<double> angles;
  for (int i = 0; i < sides; ++i) angles.push_back(kTwoPi * unit(rng));
  return polygonOnEllipse(centre, rx, ry, turn, angles);
}

Polygon lShape(const Vec2& at, double w, double h, double t, double turn) {
  Polygon p{{{0, 0}, {w, 0}, {w, t}, {t, t}, {t, h}, {0, h}}};
  for (auto& v : p.vertices) v = at + rotate(v - Vec2(w / 3, h / 3), turn);
  return p;
}

Polygon randomBody(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  switch (static_cast<int>(unit(rng) * 4)) {
    case 0: {  // a long bar, as in the slot scene
      const double l = 1.0 + 3.0 * unit(rng), w = 0.2 + 0.6 * unit(rng);
      return Polygon{{{-l / 2, -w / 2}, {l / 2, -w / 2}, {l / 2, w / 2}, {-l / 2, w / 2}}};
    }
    case 1:  // an L whose origin lies off its centroid
      return lShape({0.2, -0.1}, 1.0 + unit(rng), 0.8 + unit(rng), 0.3, 0.0);
    case 2:
      return randomConvex(rng, {0.3 * unit(rng), 0.0}, 0.5 + 0.5 * unit(rng));
    default: {  // a U (three convex pieces)
      const double s = 0.6 + 0.6 * unit(rng);
      return Polygon{{{-s, -s},
                      {s, -s},
                      {s, s},
                      {0.5 * s, s},
                      {0.5 * s, -0.4 * s},
                      {-0.5 * s, -0.4 * s},
                      {-0.5 * s, s},
                      {-s, s}}};
    }
  }
}

struct RandomWorld {
  SceneGeometryPtr geometry;
  std::vector<ObjectPlacement> held;
};

/// A seeded world; `body`, when given, replaces the random moving body (the rest is unchanged).
RandomWorld randomWorld(unsigned seed, const std::optional<Polygon>& bodyOverride = std::nullopt) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.name = "certified_" + std::to_string(seed);
  scene.workspace = {{0, 0}, {16 + 8 * unit(rng), 10 + 6 * unit(rng)}};
  const Vec2 size = scene.workspace.max;
  const int obstacles = 3 + static_cast<int>(unit(rng) * 8);
  for (int i = 0; i < obstacles; ++i) {
    const Vec2 at(size.x() * unit(rng), size.y() * unit(rng));
    Polygon p = unit(rng) < 0.3 ? lShape(at, 1 + 3 * unit(rng), 1 + 3 * unit(rng),
                                         0.2 + 0.5 * unit(rng), kTwoPi * unit(rng))
                                : randomConvex(rng, at, 0.3 + 1.5 * unit(rng));
    if (exact::polygonDefect(p)) continue;
    scene.obstacles.push_back({"o" + std::to_string(i), p});
  }
  MovableObject body;
  body.name = "BODY";
  body.polygon = randomBody(rng);
  if (bodyOverride) body.polygon = *bodyOverride;
  body.grasps = {{0, 0}};
  scene.objects.push_back(body);
  RandomWorld world;
  const int others = static_cast<int>(unit(rng) * 3);
  for (int i = 0; i < others; ++i) {
    MovableObject other;
    other.name = "HELD_" + std::to_string(i);
    other.polygon = randomBody(rng);
    other.grasps = {{0, 0}};
    scene.objects.push_back(other);
    world.held.push_back({i + 1, {size.x() * unit(rng), size.y() * unit(rng), kTwoPi * unit(rng)}});
  }
  const double clearance = unit(rng) < 0.5 ? -1.0 : 0.02 + 0.1 * unit(rng);
  world.geometry = std::make_shared<const SceneGeometry>(scene, clearance);
  return world;
}

/// A configuration inside the closed cell: each coordinate uniform, or on a face of the cell.
Pose2 sampleInCell(std::mt19937& rng, const Se2CellGrid& grid, const CellKey& key) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const CellShape shape = grid.shape(key);
  const Pose2 c = grid.centre(key);
  auto coordinate = [&](double centre, double half) {
    const double u = unit(rng);
    if (u < 0.15) return centre - half;
    if (u < 0.30) return centre + half;
    return centre + half * (2.0 * unit(rng) - 1.0);
  };
  const double u = unit(rng);
  const double theta = u < 0.15   ? shape.thetaLow
                       : u < 0.30 ? shape.thetaHigh
                                  : shape.thetaLow + (shape.thetaHigh - shape.thetaLow) * unit(rng);
  return {coordinate(c.x, shape.halfX), coordinate(c.y, shape.halfY), theta};
}

TEST(CertifiedCSpaceProperty, FullCellsHoldNoValidAndEmptyCellsNoInvalidConfiguration) {
  std::uint64_t fullSamples = 0, emptySamples = 0, mixedSamples = 0, refinedSamples = 0;
  std::uint64_t rasterFullSamples = 0, rasterEmptySamples = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const RandomWorld world = randomWorld(seed);
    auto si = makeObjectSpaceInformation(world.geometry, 0, world.held, {});
    const auto* checker =
        dynamic_cast<const RigidBodyWorkspaceProvider*>(si->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    std::mt19937 rng(1000 + seed);
    std::uniform_int_distribution<unsigned> positions(24, 96), thetas(8, 48);
    const Se2CellGrid grid =
        se2CellGrid(world.geometry->scene().workspace, positions(rng), thetas(rng));
    // Cells classified one by one (as the search does) and rasterised (as proofs do).
    CertifiedCSpace space(checker->rigidBodyWorkspace(), grid, nullptr);
    CertifiedCSpace raster(checker->rigidBodyWorkspace(), grid, nullptr);
    raster.rasterise();
    std::uniform_int_distribution<std::uint32_t> cx(0, grid.cellsX - 1), cy(0, grid.cellsY - 1),
        ct(0, grid.cellsTheta - 1);
    std::uniform_int_distribution<unsigned> levels(0, 3);
    ob::ScopedState<> state(si);
    // 400 cells, each at its eight corners (where a cell's extremes are) and two inner points:
    // 4000 configurations per world.
    for (int k = 0; k < 400; ++k) {
      CellKey key = CellKey::make(0, cx(rng), cy(rng), ct(rng));
      const unsigned level = levels(rng);
      for (unsigned l = 0; l < level; ++l) key = key.child(static_cast<unsigned>(rng() % 8));
      const CellClass c = space.classify(key);
      const CellClass rasterised = raster.classify(key);
      const CellShape shape = grid.shape(key);
      const Pose2 centre = grid.centre(key);
      for (int sample = 0; sample < 10; ++sample) {
        const Pose2 pose = sample < 8
                               ? Pose2{centre.x + ((sample & 1) ? shape.halfX : -shape.halfX),
                                       centre.y + ((sample & 2) ? shape.halfY : -shape.halfY),
                                       (sample & 4) ? shape.thetaHigh : shape.thetaLow}
                               : sampleInCell(rng, grid, key);
        setPose(state.get(), pose);
        const bool valid = si->isValid(state.get());
        if (level > 0) ++refinedSamples;
        if (c == CellClass::Full) {
          ++fullSamples;
          EXPECT_FALSE(valid) << "seed " << seed << ": valid pose (" << pose.x << ", " << pose.y
                              << ", " << pose.theta << ") in a FULL cell of level " << level;
        } else if (c == CellClass::Empty) {
          ++emptySamples;
          EXPECT_TRUE(valid) << "seed " << seed << ": invalid pose (" << pose.x << ", " << pose.y
                             << ", " << pose.theta << ") in an EMPTY cell of level " << level;
        } else {
          ++mixedSamples;
        }
        if (level == 0 && rasterised == CellClass::Full) {
          EXPECT_FALSE(valid) << "seed " << seed << ": valid pose in a rasterised FULL cell";
          ++rasterFullSamples;
        }
        if (level == 0 && rasterised == CellClass::Empty) {
          EXPECT_TRUE(valid) << "seed " << seed << ": invalid pose in a rasterised EMPTY cell";
          ++rasterEmptySamples;
        }
      }
    }
  }
  // The property says something only if every class was sampled often.
  EXPECT_GT(fullSamples, 20000u);
  EXPECT_GT(emptySamples, 20000u);
  EXPECT_GT(mixedSamples, 5000u);
  EXPECT_GT(refinedSamples, 100000u);
  EXPECT_GT(rasterFullSamples, 5000u);
  EXPECT_GT(rasterEmptySamples, 5000u);
}

TEST(CertifiedCSpaceProperty, SymmetricBodiesShareTheirSlicesAndStaySound) {
  // Bodies that a half or a quarter turn maps onto itself: the slices one period on are the
  // first period's, rasterised and one by one. Every class must hold in the later periods too.
  std::uint64_t fullSamples = 0, emptySamples = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(3000 + seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double a = 0.5 + 1.5 * unit(rng), b = 0.2 + 0.5 * unit(rng);
    Polygon body;
    unsigned order = 2;
    switch (seed % 3) {
      case 0:  // a bar
        body = Polygon{{{-a, -b}, {a, -b}, {a, b}, {-a, b}}};
        break;
      case 1:  // a square, turned
        body = Polygon{{{a, 0}, {0, a}, {-a, 0}, {0, -a}}};
        order = 4;
        break;
      default:  // an S: three convex pieces
        body = Polygon{
            {{-a, -2 * b}, {b, -2 * b}, {b, 0}, {a, 0}, {a, 2 * b}, {-b, 2 * b}, {-b, 0}, {-a, 0}}};
    }
    const RandomWorld world = randomWorld(seed, body);
    auto si = makeObjectSpaceInformation(world.geometry, 0, world.held, {});
    const auto& workspace =
        dynamic_cast<const RigidBodyWorkspaceProvider*>(si->getStateValidityChecker().get())
            ->rigidBodyWorkspace();
    // Counts the quarters divide, and counts only the halves divide (a square then shares half
    // turns at level 0 and quarter turns from level 1 on).
    const std::array<unsigned, 7> thetas{8, 6, 12, 10, 16, 24, 14};
    const Se2CellGrid grid =
        se2CellGrid(world.geometry->scene().workspace, 32 + static_cast<unsigned>(unit(rng) * 48),
                    thetas[seed % thetas.size()]);
    CertifiedCSpace space(workspace, grid, nullptr);
    CertifiedCSpace raster(workspace, grid, nullptr);
    raster.rasterise();
    // Grown by the clearance (rounded corners), the outline keeps its symmetry.
    ASSERT_EQ(space.symmetry(), order) << "seed " << seed;
    const std::uint32_t period = space.distinctSlices(0);
    const unsigned shared = grid.cellsTheta % order == 0 ? order : 2;
    ASSERT_EQ(period * shared, grid.cellsTheta) << "seed " << seed;
    ASSERT_EQ(space.distinctSlices(1) * order, 2 * grid.cellsTheta) << "seed " << seed;
    std::uniform_int_distribution<std::uint32_t> cx(0, grid.cellsX - 1), cy(0, grid.cellsY - 1),
        ct(period, grid.cellsTheta - 1);
    ob::ScopedState<> state(si);
    for (int k = 0; k < 300; ++k) {
      CellKey key = CellKey::make(0, cx(rng), cy(rng), ct(rng));
      const unsigned level = static_cast<unsigned>(rng() % 3);
      for (unsigned l = 0; l < level; ++l) key = key.child(static_cast<unsigned>(rng() % 8));
      const CellClass one = space.classify(key), rasterised = raster.classify(key);
      for (int sample = 0; sample < 10; ++sample) {
        setPose(state.get(), sampleInCell(rng, grid, key));
        const bool valid = si->isValid(state.get());
        for (const CellClass c : {one, rasterised}) {
          if (c == CellClass::Full) {
            ++fullSamples;
            EXPECT_FALSE(valid) << "seed " << seed << ": valid pose in a FULL cell, level "
                                << level;
          } else if (c == CellClass::Empty) {
            ++emptySamples;
            EXPECT_TRUE(valid) << "seed " << seed << ": invalid pose in an EMPTY cell, level "
                               << level;
          }
        }
      }
    }
  }
  EXPECT_GT(fullSamples, 20000u);
  EXPECT_GT(emptySamples, 20000u);
}

TEST(CertifiedCSpaceProperty, MixedCellsAreFewAwayFromObstacleBoundaries) {
  // Soundness alone is easy (everything MIXED); the classes must also be tight: in an empty
  // workspace the only MIXED cells lie within a cell or two of its walls.
  Scene scene;
  scene.workspace = {{0, 0}, {20, 20}};
  MovableObject body;
  body.name = "BODY";
  body.polygon = Polygon{{{-1, -0.5}, {1, -0.5}, {1, 0.5}, {-1, 0.5}}};
  body.grasps = {{0, 0}};
  scene.objects.push_back(body);
  auto geometry = std::make_shared<const SceneGeometry>(scene);
  auto si = makeObjectSpaceInformation(geometry, 0, {}, {});
  const auto* checker =
      dynamic_cast<const RigidBodyWorkspaceProvider*>(si->getStateValidityChecker().get());
  const Se2CellGrid grid = se2CellGrid(scene.workspace, 128, 64);
  CertifiedCSpace space(checker->rigidBodyWorkspace(), grid, nullptr);
  space.rasterise();
  EXPECT_EQ(space.stats().emptyCells + space.stats().mixedCells + space.stats().fullCells,
            grid.levelZeroCount());
  // A cell whose centre is 2 body radii plus 2 cells from every wall is EMPTY.
  const double keep = 2 * 1.2 + 2 * grid.cellX;
  for (std::uint32_t t = 0; t < grid.cellsTheta; t += 7)
    for (std::uint32_t y = 0; y < grid.cellsY; y += 3)
      for (std::uint32_t x = 0; x < grid.cellsX; x += 3) {
        const Pose2 c = grid.centre(CellKey::make(0, x, y, t));
        if (c.x > keep && c.x < 20 - keep && c.y > keep && c.y < 20 - keep) {
          EXPECT_EQ(space.levelZeroClass(x, y, t), CellClass::Empty) << x << " " << y << " " << t;
        }
      }
}

TEST(CertifiedCSpaceCache, LayersFoundAgainGiveTheSameClasses) {
  const RandomWorld world = randomWorld(7);
  auto si = makeObjectSpaceInformation(world.geometry, 0, world.held, {});
  const auto& workspace =
      dynamic_cast<const RigidBodyWorkspaceProvider*>(si->getStateValidityChecker().get())
          ->rigidBodyWorkspace();
  const Se2CellGrid grid = se2CellGrid(world.geometry->scene().workspace, 64, 32);
  auto cache = std::make_shared<CSpaceCache>();
  CertifiedCSpace cold(workspace, grid, cache);
  CertifiedCSpace warm(workspace, grid, cache);
  CertifiedCSpace uncached(workspace, grid, nullptr);
  cold.rasterise();
  warm.rasterise();
  uncached.rasterise();
  EXPECT_EQ(cold.stats().layersBuilt, 1u + world.held.size());
  EXPECT_EQ(warm.stats().layersBuilt, 0u);
  EXPECT_EQ(warm.stats().layersReused, 1u + world.held.size());
  EXPECT_EQ(warm.passableRows(), uncached.passableRows());
  for (std::uint32_t t = 0; t < grid.cellsTheta; ++t)
    for (std::uint32_t y = 0; y < grid.cellsY; ++y)
      for (std::uint32_t x = 0; x < grid.cellsX; ++x)
        ASSERT_EQ(warm.levelZeroClass(x, y, t), uncached.levelZeroClass(x, y, t));
  cache->clear();
  CertifiedCSpace again(workspace, grid, cache);
  again.rasterise();
  EXPECT_EQ(again.stats().layersBuilt, 1u + world.held.size());
}

// The C-space NF1's costs against Dijkstra's algorithm over the level-0 cells that are not FULL
// (26 neighbours, theta wrapping; a step into an EMPTY cell costs 1, into a MIXED one 2), on
// random worlds and grids of one and two bit words a row, whole and partial.
TEST(CSpaceDistanceProperty, CostsAreCheapestWalksThroughCellsNotFull) {
  const ob::PlannerTerminationCondition never([] { return false; });
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const RandomWorld world = randomWorld(seed);
    auto si = makeObjectSpaceInformation(world.geometry, 0, world.held, {});
    const auto& workspace =
        dynamic_cast<const RigidBodyWorkspaceProvider*>(si->getStateValidityChecker().get())
            ->rigidBodyWorkspace();
    // Rows of part of a word, of a whole word, of two words (the carry between them), of two
    // partly; four theta cells, where the rows on either side in theta are two apart.
    const std::array<std::pair<unsigned, unsigned>, 4> grids{{{40, 8}, {64, 4}, {70, 8}, {128, 4}}};
    const auto [cells, thetaCells] = grids[seed % grids.size()];
    Se2CellGrid grid = se2CellGrid(world.geometry->scene().workspace, cells, thetaCells);
    CertifiedCSpace space(workspace, grid, nullptr);
    space.rasterise();
    std::mt19937 rng(seed);
    CellKey goal;
    do {
      goal = CellKey::make(0, rng() % grid.cellsX, rng() % grid.cellsY, rng() % grid.cellsTheta);
    } while (space.levelZeroClass(goal.x(), goal.y(), goal.t()) == CellClass::Full);
    const CSpaceDistance distance(space, goal, never);
    ASSERT_TRUE(distance.complete());

    const auto nx = static_cast<int>(grid.cellsX), ny = static_cast<int>(grid.cellsY),
               nt = static_cast<int>(grid.cellsTheta);
    auto at = [&](int x, int y, int t) { return (static_cast<std::size_t>(t) * ny + y) * nx + x; };
    std::vector<int> expected(grid.levelZeroCount(), -1);
    using Entry = std::pair<int, std::array<int, 3>>;  // cost, cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    open.push(
        {0, {static_cast<int>(goal.x()), static_cast<int>(goal.y()), static_cast<int>(goal.t())}});
    std::uint64_t reached = 0, mixedReached = 0;
    while (!open.empty()) {
      const auto [cost, cell] = open.top();
      open.pop();
      const auto [x, y, t] = cell;
      if (expected[at(x, y, t)] >= 0) continue;
      expected[at(x, y, t)] = cost;
      ++reached;
      mixedReached += space.levelZeroClass(x, y, t) == CellClass::Mixed;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dt = -1; dt <= 1; ++dt) {
            const int xx = x + dx, yy = y + dy, tt = (t + dt + nt) % nt;
            if (xx < 0 || xx >= nx || yy < 0 || yy >= ny || expected[at(xx, yy, tt)] >= 0) continue;
            const CellClass c = space.levelZeroClass(xx, yy, tt);
            if (c == CellClass::Full) continue;
            open.push({cost + (c == CellClass::Mixed ? 2 : 1), {xx, yy, tt}});
          }
    }
    EXPECT_GT(mixedReached, 0u) << "seed " << seed;  // both costs are exercised
    EXPECT_EQ(distance.cellsReached(), reached) << "seed " << seed;
    for (int t = 0; t < nt; ++t)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const std::uint16_t steps = distance.steps(CellKey::make(0, x, y, t));
          const int want = expected[at(x, y, t)];
          ASSERT_EQ(steps == CSpaceDistance::kUnreached ? -1 : static_cast<int>(steps), want)
              << "seed " << seed << " cell " << x << " " << y << " " << t;
        }
  }
}

/// A valid pose of the world's body, drawn uniformly (nothing if 2000 draws all collide).
std::optional<Pose2> randomValidPose(std::mt19937& rng, const ob::SpaceInformationPtr& si,
                                     const Aabb2& area) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ob::ScopedState<> state(si);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 pose{area.min.x() + area.width() * unit(rng),
                     area.min.y() + area.height() * unit(rng), kTwoPi * unit(rng) - kPi};
    setPose(state.get(), pose);
    if (si->isValid(state.get())) return pose;
  }
  return std::nullopt;
}

/// A world split by a wall with one gap, about as wide as the body is thin (sometimes wider,
/// sometimes narrower): the queries across it are where a proof is wrong if it is unsound.
RandomWorld gappedWorld(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.name = "gapped_" + std::to_string(seed);
  scene.workspace = {{0, 0}, {20, 12}};
  MovableObject body;
  body.name = "BODY";
  body.polygon = randomBody(rng);
  body.grasps = {{0, 0}};
  scene.objects.push_back(body);
  const Aabb2 extent = boundingBox(body.polygon);
  const double thin = std::min(extent.width(), extent.height());
  const double gap = thin * (0.6 + 0.9 * unit(rng));
  const double thickness = 0.3 + 1.5 * unit(rng);
  const double low = 2.0 + 6.0 * unit(rng);
  const double x0 = 10.0 - thickness / 2, x1 = 10.0 + thickness / 2;
  scene.obstacles.push_back({"wall_low", Polygon{{{x0, 0}, {x1, 0}, {x1, low}, {x0, low}}}});
  scene.obstacles.push_back(
      {"wall_high", Polygon{{{x0, low + gap}, {x1, low + gap}, {x1, 12}, {x0, 12}}}});
  const int rocks = static_cast<int>(unit(rng) * 4);
  for (int i = 0; i < rocks; ++i) {
    Polygon p = randomConvex(rng, {20 * unit(rng), 12 * unit(rng)}, 0.3 + 0.8 * unit(rng));
    if (!exact::polygonDefect(p)) scene.obstacles.push_back({"rock" + std::to_string(i), p});
  }
  RandomWorld world;
  const double clearance = unit(rng) < 0.5 ? -1.0 : 0.02 + 0.05 * unit(rng);
  world.geometry = std::make_shared<const SceneGeometry>(scene, clearance);
  return world;
}

// Every "proved infeasible" is cross-checked by a planner that knows nothing of the certified
// space: PRM, given 2 s, must find no path either. Queries cross a wall's gap about as wide as
// the body is thin, so both answers come up.
TEST(CertifiedCSpaceProperty, EveryProofAcrossRandomGapsIsConfirmedByPrm) {
  int proofs = 0, solved = 0;
  for (unsigned seed = 1; seed <= 40 && proofs < 4; ++seed) {
    const RandomWorld world = gappedWorld(seed);
    auto si = makeObjectSpaceInformation(world.geometry, 0, world.held, {});
    std::mt19937 rng(5000 + seed);
    const auto start = randomValidPose(rng, si, {{0, 0}, {8, 12}});
    const auto goal = randomValidPose(rng, si, {{12, 0}, {20, 12}});
    if (!start || !goal) continue;
    ob::ScopedState<> from(si), to(si);
    setPose(from.get(), *start);
    setPose(to.get(), *goal);
    auto pf = std::make_shared<PotentialField>(si);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(from, to);
    pf->setProblemDefinition(pdef);
    pf->setup();
    // Undecided queries (not found within the limit) are skipped.
    const ob::PlannerStatus status = pf->ob::Planner::solve(0.5 * plannerTimeScale());
    if (status == ob::PlannerStatus::EXACT_SOLUTION) ++solved;
    if (!pf->provedInfeasible()) continue;
    ++proofs;
    ompl::geometric::SimpleSetup prm(si);
    prm.setStartAndGoalStates(from, to);
    prm.setPlanner(std::make_shared<ompl::geometric::PRM>(si));
    prm.solve(2.0 * plannerTimeScale());
    EXPECT_FALSE(prm.haveExactSolutionPath())
        << "world " << seed << ": pf proved infeasible, PRM found a path";
  }
  EXPECT_GE(proofs, 4) << "too few proofs to cross-check";
  EXPECT_GE(solved, 2);
  RecordProperty("proofs", proofs);
  RecordProperty("solved", solved);
}

}  // namespace
}  // namespace mamp::planners
