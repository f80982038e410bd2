// The scene writer's text loads back as the same scene, for every bundled scene.
#include "mamp/core/scene_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

void expectSamePolygon(const Polygon& a, const Polygon& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
}

void expectSamePose(const Pose2& a, const Pose2& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.workspace.min, b.workspace.min);
  EXPECT_EQ(a.workspace.max, b.workspace.max);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    expectSamePolygon(a.obstacles[i].polygon, b.obstacles[i].polygon);
  }
  ASSERT_EQ(a.arms.size(), b.arms.size());
  for (std::size_t i = 0; i < a.arms.size(); ++i) {
    EXPECT_EQ(a.arms[i].name, b.arms[i].name);
    EXPECT_EQ(a.arms[i].base, b.arms[i].base);
    EXPECT_EQ(a.arms[i].link1, b.arms[i].link1);
    EXPECT_EQ(a.arms[i].link2, b.arms[i].link2);
    EXPECT_EQ(a.arms[i].linkWidth, b.arms[i].linkWidth);
    EXPECT_EQ(a.arms[i].rest, b.arms[i].rest);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const auto& x = a.objects[i];
    const auto& y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    expectSamePolygon(x.polygon, y.polygon);
    EXPECT_EQ(x.armsRequired, y.armsRequired);
    EXPECT_EQ(x.grasps, y.grasps);
    expectSamePose(x.initial, y.initial);
    ASSERT_EQ(x.goal.has_value(), y.goal.has_value());
    if (x.goal) expectSamePose(*x.goal, *y.goal);
  }
  EXPECT_EQ(a.planning.node.size(), b.planning.node.size());
}

TEST(SceneWriter, EveryBundledSceneRoundTrips) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("scenes"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene original = loadScene(entry.path().string());
    const Scene reread = parseScene(sceneToYaml(original, "a comment\nof two lines"), "written");
    expectSameScene(original, reread);
    ++scenes;
  }
  EXPECT_GE(scenes, 9);
}

TEST(SceneWriter, EditedGoalsAndAwkwardNamesSurvive) {
  Scene scene = loadScene(test::sourcePath("scenes/one_arm.yaml"));
  scene.name = "a \"quoted\" name: with colon";
  scene.objects[0].goal = Pose2{3.0 + 1.0 / 3.0, 2.0, -0.1};
  const Scene reread = parseScene(sceneToYaml(scene), "written");
  expectSameScene(scene, reread);
  scene.objects[0].goal.reset();
  EXPECT_FALSE(parseScene(sceneToYaml(scene), "written").objects[0].goal.has_value());
}

TEST(SceneWriter, NumbersAreShortestRoundTrip) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(1e-300), "1e-300");
  EXPECT_EQ(formatPoint(Vec2(1.5, -2.0)), "[1.5, -2]");
}

}  // namespace
}  // namespace mamp
