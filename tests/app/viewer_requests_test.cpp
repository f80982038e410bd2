// The viewer's request bodies: JSON that is not UTF-8, malformed or too deep is refused with its
// place; goal and plan requests are read as documented (docs/viewer.md).
#include "viewer/viewer_requests.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp::viewer {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

InputError refusal(const std::string& body) {
  try {
    parseRequestBody(body);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << body;
  return InputError("", 0, 0, "");
}

TEST(ViewerRequests, BodiesParseToJsonAndAnEmptyOneToNull) {
  EXPECT_TRUE(parseRequestBody("").is_null());
  EXPECT_EQ(parseRequestBody(R"({"goals": {"OBJ_1": [1, 2, 0]}})")["goals"]["OBJ_1"][1], 2);
  EXPECT_EQ(parseRequestBody("{\"goals\": {\"Gr\xC3\xBC\xC3\x9F"
                             "e\": null}}")["goals"]
                .size(),
            1u);
}

TEST(ViewerRequests, BadBodiesAreRefusedWithTheirPlace) {
  const InputError utf8 = refusal("{\"goals\":\n {\"OBJ\xFF\": null}}");
  EXPECT_EQ(utf8.file(), "request");
  EXPECT_EQ(utf8.line(), 2);
  EXPECT_EQ(utf8.column(), 7);
  EXPECT_THAT(utf8.problem(), HasSubstr("not UTF-8"));

  const InputError malformed = refusal("{\"goals\":\n  {\"OBJ_1\": [1, 2,, 0]}}");
  EXPECT_EQ(malformed.line(), 2);
  EXPECT_EQ(malformed.column(), 19);
  EXPECT_THAT(malformed.problem(), HasSubstr("not valid JSON"));

  EXPECT_THAT(refusal(std::string(100000, '[') + std::string(100000, ']')).problem(),
              HasSubstr("nested deeper than 16"));
  EXPECT_NO_THROW(parseRequestBody(std::string(16, '[') + std::string(16, ']')));
  EXPECT_THAT(refusal("[1e999]").problem(), HasSubstr("not valid JSON"));
}

TEST(ViewerRequests, GoalRequestsApplyAllOrNothing) {
  const Scene scene = loadScene(test::sourcePath("scenes/koga1992.yaml"));
  const Scene edited =
      sceneWithGoals(scene, {{"goals", {{"OBJ_1", {10.0, 3.0, 0.25}}, {"OBJ_3", nullptr}}}});
  EXPECT_EQ(edited.objects[0].goal->theta, 0.25);
  EXPECT_FALSE(edited.objects[2].goal);
  EXPECT_THROW(sceneWithGoals(scene, json::array()), InputError);
  EXPECT_THROW(sceneWithGoals(scene, {{"goals", {{"OBJ_1", {1.0, "x", 0.0}}}}}), InputError);
  EXPECT_THROW(sceneWithGoals(scene, {{"goals", {{"OBJ_1", {1.0, 2.0}}}}}), InputError);
}

TEST(ViewerRequests, PlanRequestsChoosePlannersAndParallelization) {
  const sequencing::PipelineConfig base;
  const auto config =
      configForPlanRequest(base, {{"object_planner", "RRTConnect"}, {"parallelize", false}});
  EXPECT_EQ(config.planning.objectPlanner.type, "RRTConnect");
  EXPECT_EQ(config.planning.armPlanner.type, base.planning.armPlanner.type);
  EXPECT_FALSE(config.parallelize);
  EXPECT_EQ(configForPlanRequest(base, nullptr).planning.objectPlanner.type,
            base.planning.objectPlanner.type);
  EXPECT_THROW(configForPlanRequest(base, "RRT"), InputError);
  EXPECT_THROW(configForPlanRequest(base, {{"arm_planner", 3}}), InputError);
  EXPECT_THROW(configForPlanRequest(base, {{"arm_planner", "nope"}}), InputError);
  EXPECT_THROW(configForPlanRequest(base, {{"speed", 2}}), InputError);
}

}  // namespace
}  // namespace mamp::viewer
