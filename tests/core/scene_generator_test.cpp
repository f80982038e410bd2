// The scene generator: the same options give the same bytes, every scene it returns passes the
// preliminary checks and loads back as written, the options shape the scene, and when no layout
// works it says why.
#include "mamp/core/scene_generator.h"

#include <set>

#include <gtest/gtest.h>

#include "mamp/core/planning_spaces.h"
#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/core/scene_loader.h"
#include "mamp/core/scene_writer.h"

namespace mamp {
namespace {

std::string yamlOf(const SceneGeneratorOptions& options) {
  const GeneratedScene generated = generateScene(options);
  EXPECT_TRUE(generated.scene.has_value()) << generated.failure;
  return generated.scene ? sceneToYaml(*generated.scene) : "";
}

TEST(SceneGenerator, TheSameSeedGivesTheSameBytesAndAnotherSeedAnotherScene) {
  SceneGeneratorOptions options;
  options.objects = 7;
  options.arms = 3;
  options.pockets = 2;
  const std::string a = yamlOf(options);
  EXPECT_EQ(a, yamlOf(options));
  options.seed = 2;
  EXPECT_NE(a, yamlOf(options));
}

void expectPassesTheChecks(const Scene& scene, const std::string& label) {
  // As `mamp check` runs them with the default settings: the planner's clearance and reach margin.
  const SceneGeometry geometry(scene, defaultClearance(scene.workspace));
  const CheckReport report = runPreliminaryChecks(geometry, defaultCollisionStep(scene.workspace));
  for (const auto& f : report.failures())
    ADD_FAILURE() << label << ": " << f.subject << ": " << f.check << " -- " << f.detail;
}

TEST(SceneGenerator, EveryScenePassesTheChecksAndLoadsBackAsWritten) {
  int generated = 0;
  for (int arms = 1; arms <= 4; ++arms)
    for (const int objects : {1, 3, 8, 16, 40})
      for (const bool overlap : {true, false})
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          SceneGeneratorOptions options;
          options.seed = seed * 101 + static_cast<std::uint64_t>(objects);
          options.objects = objects;
          options.arms = arms;
          options.reachesOverlap = overlap;
          options.pockets = static_cast<int>(seed % 3);
          options.feeders = seed != 2;
          options.graspPoints = seed == 3 ? 1 : 2;
          options.obstacles = objects / 2;
          options.attempts = 10;
          ASSERT_EQ(checkGeneratorOptions(options), "");
          const std::string label = describeGeneratorOptions(options);
          const GeneratedScene result = generateScene(options);
          if (!result.scene) {  // allowed, with a reason (few layouts fail at these sizes)
            EXPECT_FALSE(result.failure.empty()) << label;
            continue;
          }
          ++generated;
          const Scene& scene = *result.scene;
          expectPassesTheChecks(scene, label);
          EXPECT_EQ(static_cast<int>(scene.objects.size()), objects) << label;
          EXPECT_EQ(static_cast<int>(scene.arms.size()), arms) << label;
          const std::string text = sceneToYaml(scene);
          const Scene loaded = parseScene(text, label);
          EXPECT_EQ(sceneToYaml(loaded), text) << label;
        }
  EXPECT_GE(generated, 110);  // of 120
}

TEST(SceneGenerator, OptionsShapeTheScene) {
  SceneGeneratorOptions options;
  options.seed = 5;
  options.objects = 8;
  options.twoArmObjects = 3;
  options.arms = 2;
  options.pockets = 2;
  options.obstacles = 4;
  const GeneratedScene result = generateScene(options);
  ASSERT_TRUE(result.scene) << result.failure;
  const Scene& scene = *result.scene;
  int twoArm = 0, rocks = 0, rails = 0, walls = 0;
  for (const auto& o : scene.objects) {
    twoArm += o.armsRequired == 2;
    EXPECT_EQ(o.grasps.size(), 2u);  // two-arm objects, and one-arm ones with --grasp-points 2
  }
  for (const auto& o : scene.obstacles) {
    rocks += o.name.rfind("rock_", 0) == 0;
    rails += o.name.rfind("feeder_rail_", 0) == 0;
    walls += o.name.rfind("pocket_", 0) == 0;
  }
  EXPECT_EQ(twoArm, 3);
  EXPECT_EQ(rocks, 4);
  EXPECT_GE(rails, 3);
  EXPECT_EQ(walls, 2);
  // Feeders: the one-arm objects are delivered along the left wall.
  int fed = 0;
  for (const auto& o : scene.objects) fed += o.armsRequired == 1 && o.initial.x < 2.5;
  EXPECT_EQ(fed, 5);
  // Pockets: goals lined up at the right end, closed by the wall.
  int pocketed = 0;
  for (const auto& o : scene.objects)
    pocketed += o.goal && o.goal->x > scene.workspace.max.x() - 0.4 * scene.workspace.width() &&
                (o.goal->y > scene.workspace.max.y() - 2.6 || o.goal->y < 2.6) &&
                o.goal->theta == 0.0;
  EXPECT_GE(pocketed, 2);

  options.graspPoints = 1;
  const GeneratedScene single = generateScene(options);
  ASSERT_TRUE(single.scene) << single.failure;
  for (const auto& o : single.scene->objects)
    EXPECT_EQ(o.grasps.size(), o.armsRequired == 1 ? 1u : 2u);
}

TEST(SceneGenerator, ReachesApartLeaveEachArmItsOwnRegion) {
  SceneGeneratorOptions options;
  options.arms = 3;
  options.reachesOverlap = false;
  options.twoArmObjects = 0;
  const GeneratedScene result = generateScene(options);
  ASSERT_TRUE(result.scene) << result.failure;
  const auto& arms = result.scene->arms;
  for (std::size_t a = 0; a < arms.size(); ++a)
    for (std::size_t b = a + 1; b < arms.size(); ++b)
      EXPECT_GT((arms[a].base - arms[b].base).norm(),
                arms[a].link1 + arms[a].link2 + arms[b].link1 + arms[b].link2);
  options.reachesOverlap = true;
  const GeneratedScene overlapping = generateScene(options);
  ASSERT_TRUE(overlapping.scene) << overlapping.failure;
  const auto& near = overlapping.scene->arms;
  EXPECT_LT((near[0].base - near[1].base).norm(),
            near[0].link1 + near[0].link2 + near[1].link1 + near[1].link2);
}

TEST(SceneGenerator, SaysWhyItGivesUp) {
  SceneGeneratorOptions options;
  options.objects = 10;
  options.twoArmObjects = 10;
  options.reachesOverlap = false;
  options.attempts = 3;
  const GeneratedScene result = generateScene(options);
  ASSERT_FALSE(result.scene.has_value());
  EXPECT_EQ(result.attempts, 3);
  EXPECT_NE(result.failure.find("OBJ_"), std::string::npos) << result.failure;
  EXPECT_NE(result.failure.find("where two arms reach two of its grasp points"), std::string::npos)
      << result.failure;
}

TEST(SceneGenerator, RefusesOptionsOutOfRange) {
  SceneGeneratorOptions options;
  options.objects = 41;
  EXPECT_NE(checkGeneratorOptions(options), "");
  options.objects = 4;
  options.arms = 5;
  EXPECT_NE(checkGeneratorOptions(options), "");
  options.arms = 1;
  options.twoArmObjects = 1;
  EXPECT_NE(checkGeneratorOptions(options), "");
  options.twoArmObjects = 0;
  options.pockets = 3;
  EXPECT_NE(checkGeneratorOptions(options), "");
  options.pockets = 0;
  EXPECT_EQ(checkGeneratorOptions(options), "");
}

}  // namespace
}  // namespace mamp
