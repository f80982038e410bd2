#include "mamp/core/scene_geometry.h"

#include <gtest/gtest.h>

#include <random>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/exact_geometry.h"
#include "mamp/core/scene_loader.h"

namespace mamp {
namespace {

Scene clearanceScene() {
  return parseScene(
      "name: clearance\n"
      "workspace: {min: [0, 0], max: [10, 10]}\n"
      "obstacles:\n"
      "  - {name: wall, polygon: [[5, 0], [6, 0], [6, 10], [5, 10]]}\n"
      "arms:\n"
      "  - {name: A, base: [1, 9], links: [2, 2], link_width: 0.2, rest: [0, 0, 0]}\n"
      "  - {name: B, base: [1, 1], links: [2, 2], link_width: 0.2, rest: [0, 0, 0]}\n"
      "objects:\n"
      "  - {name: box, polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]], "
      "arms_required: 1,\n"
      "     grasps: [[0, 0]], initial: [2, 5, 0]}\n",
      "clearance.yaml");
}

TEST(SceneGeometry, PlacementsKeepTheClearanceFromObstaclesObjectsAndWalls) {
  const SceneGeometry exact(clearanceScene(), 0.0);
  const SceneGeometry spaced(clearanceScene(), 0.1);
  const Pose2 near{4.45, 5.0, 0.0};  // 0.05 from the wall
  EXPECT_LT(exact.firstObstacleHit(0, near), 0);
  EXPECT_EQ(spaced.firstObstacleHit(0, near), 0);
  const Pose2 clear{4.35, 5.0, 0.0};  // 0.15 from the wall
  EXPECT_LT(spaced.firstObstacleHit(0, clear), 0);
  const Pose2 byTheWall{0.55, 5.0, 0.0};  // 0.05 from the workspace's left side
  EXPECT_TRUE(exact.insideWorkspace(0, byTheWall));
  EXPECT_FALSE(spaced.insideWorkspace(0, byTheWall));
  // Two objects: the moving one keeps the clearance from the one held still.
  EXPECT_FALSE(exact.objectsCollide(0, {2, 5, 0}, 0, {3.05, 5, 0}));
  EXPECT_TRUE(spaced.objectsCollide(0, {2, 5, 0}, 0, {3.05, 5, 0}));
  EXPECT_FALSE(spaced.objectsCollide(0, {2, 5, 0}, 0, {3.15, 5, 0}));
  EXPECT_TRUE(spaced.objectsCollide(0, {2, 5, 0}, 0, {3.15, 5, 0}, /*bothMoving=*/true));
  // The grown outline contains every point within the clearance of the object.
  const Polygon grown = spaced.clearanceShape(0).polygon();
  for (const Vec2& probe : {Vec2(0.59, 0.0), Vec2(0.0, -0.59), Vec2(0.57, 0.57)})
    EXPECT_TRUE(exact::pointInPolygon(probe, grown)) << probe.transpose();
  EXPECT_EQ(spaced.clearance(), 0.1);
}

TEST(SceneGeometry, ArmLinksKeepTheClearanceFromEachOther) {
  // A hangs down from (1, 9) to (1, 5); B stands up from (1, 1). With B's second link 0.25 short,
  // the wrists' capsules (radius 0.1) are 0.05 apart: clear exactly, too close for clearance 0.1
  // (arms keep twice the clearance, as both may move), clear for 0.02.
  Scene scene = clearanceScene();
  scene.arms[1].link2 = 1.75;
  const ArmConfig down{-kPi / 2, 0, 0};
  const ArmConfig up{kPi / 2, 0, 0};
  EXPECT_FALSE(SceneGeometry(scene, 0.0).armsCollide(0, down, 1, up));
  const SceneGeometry spaced(scene, 0.1);
  EXPECT_TRUE(spaced.armsCollide(0, down, 1, up));
  EXPECT_TRUE(spaced.armsCollide(1, up, 0, down));
  EXPECT_TRUE(SceneGeometry(scene, 0.03).armsCollide(0, down, 1, up));  // 2 x 0.03 > 0.05
  EXPECT_FALSE(SceneGeometry(scene, 0.02).armsCollide(0, down, 1, up));
}

// The parallelizer skips a span when the arms are farther apart at its start than both can move
// along it (maxLinkDisplacement): then no configuration on the way may collide. Checked on random
// joint-space segments of two arms that share a workspace, densely sampled.
TEST(SceneGeometry, ArmsFartherApartThanTheyCanMoveStayClearAlongTheirSegments) {
  Scene shared = clearanceScene();
  shared.arms[1].base = Vec2(2.5, 6.5);  // within reach of A, so that they often meet
  const SceneGeometry geometry(shared, 0.05);
  const Scene& scene = geometry.scene();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const auto randomConfig = [&] { return ArmConfig{angle(rng), angle(rng), angle(rng)}; };
  int skipped = 0, colliding = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const ArmConfig a0 = randomConfig(), b0 = randomConfig();
    // Short and long moves, and one arm standing still in a quarter of the trials.
    const double span = trial % 2 ? 0.3 : 1.5;
    ArmConfig a1 = a0, b1 = b0;
    for (int j = 0; j < 2; ++j) {
      a1[j] += span * angle(rng) / kPi;
      if (trial % 4) b1[j] += span * angle(rng) / kPi;
    }
    const double separation = geometry.armsSeparation(0, forwardKinematics(scene.arms[0], a0), 1,
                                                      forwardKinematics(scene.arms[1], b0));
    // armsCollide is the separation at most 0.
    EXPECT_EQ(geometry.armsCollide(0, a0, 1, b0), separation <= 0.0) << separation;
    colliding += separation <= 0.0;
    const double reach =
        maxLinkDisplacement(scene.arms[0], a0, a1) + maxLinkDisplacement(scene.arms[1], b0, b1);
    if (!(separation > reach)) continue;
    ++skipped;
    for (int k = 1; k <= 200; ++k) {
      const double t = k / 200.0;
      ASSERT_FALSE(geometry.armsCollide(0, interpolate(a0, a1, t), 1, interpolate(b0, b1, t)))
          << "trial " << trial << " t " << t << " separation " << separation << " reach " << reach;
    }
  }
  // Both kinds of case were met.
  EXPECT_GT(skipped, 100);
  EXPECT_GT(colliding, 100);
}

TEST(SceneGeometry, DefaultClearanceIsHalfTheDefaultCollisionStep) {
  const SceneGeometry geometry(clearanceScene());
  EXPECT_DOUBLE_EQ(geometry.clearance(), 0.005 * 10.0);
}

}  // namespace
}  // namespace mamp
