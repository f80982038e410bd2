// The viewer's session: the state it shows, goals set from requests (all or nothing), and the
// plans it computes, which must validate.
#include "viewer/viewer_session.h"

#include <chrono>
#include <future>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "support/test_paths.h"

namespace mamp::viewer {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

Scene bundled(const std::string& name) {
  return loadScene(test::sourcePath("scenes/" + name));
}

ViewerSession sessionFor(const Scene& scene) {
  sequencing::PipelineConfig config;
  sequencing::readPipelineConfig(YamlReader(scene.planning.sourceFile), scene.planning.node,
                                 config);
  return ViewerSession(scene, config);
}

std::vector<std::string> failedChecks(const json& checks) {
  std::vector<std::string> failed;
  for (const auto& c : checks)
    if (!c["passed"].get<bool>())
      failed.push_back(c["subject"].get<std::string>() + ": " + c["check"].get<std::string>());
  return failed;
}

// The plan in an answer, read back through the plan reader and checked by the validator.
void expectValidPlan(const json& plan, const Scene& scene) {
  ASSERT_TRUE(plan.is_object());
  const sequencing::Plan parsed = sequencing::parsePlan(plan.dump(), "answer", scene);
  const auto report = sequencing::validatePlan(scene, parsed);
  EXPECT_TRUE(report.valid()) << report.summary();
}

TEST(ViewerSession, StateShowsTheSceneItsChecksAndThePlanners) {
  const Scene scene = bundled("koga1992.yaml");
  ViewerSession session = sessionFor(scene);
  const json state = session.state();
  EXPECT_EQ(state["scene"]["name"], "koga1992");
  ASSERT_EQ(state["scene"]["objects"].size(), 3u);
  EXPECT_EQ(state["scene"]["objects"][1]["arms_required"], 2);
  EXPECT_EQ(state["scene"]["arms"][0]["links"].size(), 2u);
  EXPECT_EQ(state["scene"]["obstacles"].size(), scene.obstacles.size());
  EXPECT_TRUE(failedChecks(state["checks"]).empty());
  EXPECT_GE(state["checks"].size(), 19u);
  EXPECT_TRUE(state["plan"].is_null());
  EXPECT_EQ(state["planning"]["object_planner"], "pf");
  const auto& names = state["planning"]["planners"];
  EXPECT_NE(std::find(names.begin(), names.end(), "RRTConnect"), names.end());
}

TEST(ViewerSession, AGoalOnAnObstacleFailsItsCheck) {
  const Scene scene = bundled("koga1992.yaml");
  ViewerSession session = sessionFor(scene);
  const json state = session.setGoals({{"goals", {{"OBJ_1", {16.3, 6.8, 0.0}}}}});
  EXPECT_THAT(failedChecks(state["checks"]), ::testing::ElementsAre("OBJ_1: goal collision-free"));
  EXPECT_EQ(state["scene"]["objects"][0]["goal"], json({16.3, 6.8, 0.0}));
  const json answer = session.plan(json::object());
  EXPECT_EQ(answer["outcome"], "check_failed");
  EXPECT_TRUE(answer["plan"].is_null());
}

TEST(ViewerSession, GoalRequestsAreAllOrNothing) {
  const Scene scene = bundled("koga1992.yaml");
  ViewerSession session = sessionFor(scene);
  const json before = session.state()["scene"];
  try {
    session.setGoals({{"goals", {{"OBJ_1", {10.0, 3.0, 0.0}}, {"OBJ_9", {1.0, 2.0, 3.0}}}}});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no object named 'OBJ_9'"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'OBJ_"));
  }
  EXPECT_EQ(session.state()["scene"], before);
}

TEST(ViewerSession, MalformedGoalRequestsSayWhatWasExpected) {
  ViewerSession session = sessionFor(bundled("one_arm.yaml"));
  const std::vector<std::pair<json, std::string>> cases = {
      {json::array(), "expected {\"goals\""},
      {{{"goals", 3}}, "expected {\"goals\""},
      {{{"goals", {{"BLOCK", {1.0, 2.0}}}}}, "goals.BLOCK: expected [x, y, theta]"},
      {{{"goals", {{"BLOCK", {1.0, "two", 0.0}}}}}, "goals.BLOCK[1]: expected a number"},
      {{{"goals", {{"BLOCK", {9.8, 4.0, 0.0}}}}}, "outside the workspace"},
  };
  for (const auto& [request, message] : cases) {
    SCOPED_TRACE(request.dump());
    try {
      session.setGoals(request);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  }
}

TEST(ViewerSession, PlansValidateAndAGoalChangeDropsThePlan) {
  const Scene scene = bundled("one_arm.yaml");
  ViewerSession session = sessionFor(scene);
  const json answer = session.plan({{"parallelize", true}});
  ASSERT_EQ(answer["outcome"], "planned") << answer.dump();
  EXPECT_TRUE(answer["validation"]["valid"].get<bool>());
  expectValidPlan(answer["plan"], scene);
  EXPECT_GT(answer["summary"]["makespan"].get<double>(), 0.0);
  EXPECT_EQ(answer["summary"]["object_queries"], 1);
  EXPECT_EQ(session.state()["plan"], answer["plan"]);

  session.setGoals({{"goals", {{"BLOCK", {7.0, 3.5, 0.5}}}}});
  EXPECT_TRUE(session.state()["plan"].is_null());
  const json moved = session.plan(json::object());
  ASSERT_EQ(moved["outcome"], "planned") << moved.dump();
  Scene edited = scene;
  edited.objects[0].goal = Pose2{7.0, 3.5, 0.5};
  expectValidPlan(moved["plan"], edited);
}

TEST(ViewerSession, PlannersCanBeSwappedPerRequest) {
  ompl::RNG::setSeed(3);
  const Scene scene = bundled("handoff.yaml");
  ViewerSession session = sessionFor(scene);
  const json answer =
      session.plan({{"object_planner", "RRTConnect"}, {"arm_planner", "RRTConnect"}});
  ASSERT_EQ(answer["outcome"], "planned") << answer.dump();
  expectValidPlan(answer["plan"], scene);
  try {
    session.plan({{"object_planner", "RRTConnekt"}});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("RRTConnect"));
  }
  EXPECT_THROW(session.plan({{"speed", 2}}), InputError);
  EXPECT_THROW(session.plan({{"parallelize", "yes"}}), InputError);
}

TEST(ViewerSession, NoPlanGivesTheReasons) {
  ViewerSession session = sessionFor(bundled("no_solution.yaml"));
  const json answer = session.plan(json::object());
  EXPECT_EQ(answer["outcome"], "no_plan");
  EXPECT_TRUE(answer["plan"].is_null());
  ASSERT_FALSE(answer["rejections"].empty());
  EXPECT_EQ(answer["rejections"][0]["stage"], "sequencing");
  EXPECT_THAT(answer["rejections"][0]["reason"].get<std::string>(), HasSubstr("infeasible"));
}

TEST(ViewerSession, SavedSceneLoadsBackWithTheEditedGoals) {
  ViewerSession session = sessionFor(bundled("koga1992.yaml"));
  session.setGoals({{"goals", {{"OBJ_1", {10.0, 3.0, 0.25}}, {"OBJ_3", nullptr}}}});
  const Scene saved = parseScene(session.sceneYaml(), "saved");
  EXPECT_EQ(saved.objects[0].goal->x, 10.0);
  EXPECT_EQ(saved.objects[0].goal->theta, 0.25);
  EXPECT_FALSE(saved.objects[2].goal.has_value());
  EXPECT_EQ(saved.arms.size(), 2u);
}

TEST(ViewerSession, APlanFileOfAnotherSceneIsRefused) {
  const std::string dir = test::temporaryDirectory();
  const Scene oneArm = bundled("one_arm.yaml");
  ViewerSession planner = sessionFor(oneArm);
  const json answer = planner.plan(json::object());
  ASSERT_EQ(answer["outcome"], "planned");
  sequencing::writePlan(sequencing::parsePlan(answer["plan"].dump(), "answer", oneArm), oneArm,
                        dir + "/plan.json");
  ViewerSession other = sessionFor(bundled("handoff.yaml"));
  EXPECT_THROW(other.loadPlan(dir + "/plan.json"), InputError);
  planner.loadPlan(dir + "/plan.json");
  expectValidPlan(planner.state()["plan"], oneArm);
}

TEST(ViewerSession, WhilePlanningTheStateAnswersAndChangesAreRefused) {
  const Scene scene = bundled("koga1992.yaml");
  ViewerSession session = sessionFor(scene);
  EXPECT_FALSE(session.state()["busy"].get<bool>());
  // pf proves OBJ_1 cannot pass OBJ_2's goal: long enough to ask in between.
  auto first = std::async(std::launch::async, [&] { return session.plan(json::object()); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!session.state()["busy"].get<bool>()) {
    ASSERT_NE(first.wait_for(std::chrono::milliseconds(1)), std::future_status::ready)
        << "the plan finished before it was seen busy";
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
  }
  EXPECT_THROW(session.plan(json::object()), SessionBusy);
  EXPECT_THROW(session.setGoals({{"goals", {{"OBJ_1", nullptr}}}}), SessionBusy);
  // A bad request is still a bad request, busy or not.
  EXPECT_THROW(session.plan({{"speed", 2}}), InputError);
  const json answer = first.get();
  ASSERT_EQ(answer["outcome"], "planned");
  expectValidPlan(answer["plan"], scene);
  EXPECT_FALSE(session.state()["busy"].get<bool>());
  EXPECT_EQ(session.state()["plan"], answer["plan"]);
  // Afterwards, changes are taken again.
  session.setGoals({{"goals", {{"OBJ_1", {16.3, 12.25, 0.1}}}}});
  EXPECT_TRUE(session.state()["plan"].is_null());
}

}  // namespace
}  // namespace mamp::viewer
