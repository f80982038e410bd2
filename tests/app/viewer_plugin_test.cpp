// A plugin's planner is one of the viewer's choices, and a plan the viewer makes with it
// validates.
#include <gtest/gtest.h>

#include <algorithm>

#include "mamp/core/scene_loader.h"
#include "mamp/planners/plugin_loader.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "support/test_paths.h"
#include "viewer/viewer_session.h"

namespace mamp::viewer {
namespace {

using nlohmann::json;

TEST(ViewerPlugin, APluginPlannerIsAChoiceAndPlans) {
  planners::loadPlugin(test::testPlugin("mamp_astar"));
  const Scene scene = loadScene(test::sourcePath("scenes/one_arm.yaml"));
  ViewerSession session(scene, sequencing::PipelineConfig{});
  const json planners = session.state()["planning"]["planners"];
  EXPECT_NE(std::find(planners.begin(), planners.end(), "astar"), planners.end());

  const json answer = session.plan({{"object_planner", "astar"}, {"arm_planner", "astar"}});
  ASSERT_EQ(answer["outcome"], "planned") << answer.dump();
  const auto plan = sequencing::parsePlan(answer["plan"].dump(), "answer", scene);
  const auto report = sequencing::validatePlan(scene, plan);
  EXPECT_TRUE(report.valid()) << report.summary();
}

}  // namespace
}  // namespace mamp::viewer
