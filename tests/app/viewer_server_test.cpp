// The viewer's HTTP server on a real local port: the page, the JSON API, errors as 400 with the
// reason, and the plans it serves, which must validate.
#include "viewer/viewer_server.h"

#include <chrono>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <httplib.h>

#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "support/test_paths.h"

namespace mamp::viewer {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

// A server for one scene on a free port, answering from a thread for the test's lifetime.
class RunningViewer {
 public:
  explicit RunningViewer(const std::string& sceneName)
      : scene_(loadScene(test::sourcePath("scenes/" + sceneName))),
        session_(scene_, sequencing::PipelineConfig{}),
        server_(session_),
        port_(server_.bind("127.0.0.1", 0)),
        thread_([this] { server_.serve(); }),
        client_("127.0.0.1", port_) {
    client_.set_read_timeout(120, 0);
    while (!server_.serving()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~RunningViewer() {
    server_.stop();
    thread_.join();
  }

  const Scene& scene() const { return scene_; }
  int port() const { return port_; }
  httplib::Client& client() { return client_; }

 private:
  Scene scene_;
  ViewerSession session_;
  ViewerServer server_;
  int port_;
  std::thread thread_;
  httplib::Client client_;
};

TEST(ViewerServer, ServesThePage) {
  RunningViewer viewer("one_arm.yaml");
  auto page = viewer.client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_THAT(page->get_header_value("Content-Type"), HasSubstr("text/html"));
  EXPECT_THAT(page->body, HasSubstr("<script src=\"/viewer.js\">"));
  auto script = viewer.client().Get("/viewer.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_THAT(script->body, HasSubstr("function armJoints"));
  auto style = viewer.client().Get("/viewer.css");
  ASSERT_TRUE(style);
  EXPECT_THAT(style->get_header_value("Content-Type"), HasSubstr("text/css"));
  auto missing = viewer.client().Get("/nothing-here");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST(ViewerServer, GoalsPlansAndTheSavedScene) {
  RunningViewer viewer("one_arm.yaml");
  auto state = viewer.client().Get("/api/state");
  ASSERT_TRUE(state);
  ASSERT_EQ(state->status, 200);
  EXPECT_EQ(json::parse(state->body)["scene"]["name"], "one_arm");

  const json goals = {{"goals", {{"BLOCK", {7.0, 3.5, 0.5}}}}};
  auto set = viewer.client().Put("/api/goals", goals.dump(), "application/json");
  ASSERT_TRUE(set);
  ASSERT_EQ(set->status, 200) << set->body;
  EXPECT_EQ(json::parse(set->body)["scene"]["objects"][0]["goal"], json({7.0, 3.5, 0.5}));

  auto planned = viewer.client().Post("/api/plan", "{}", "application/json");
  ASSERT_TRUE(planned);
  ASSERT_EQ(planned->status, 200) << planned->body;
  const json answer = json::parse(planned->body);
  ASSERT_EQ(answer["outcome"], "planned");

  auto saved = viewer.client().Get("/api/scene.yaml");
  ASSERT_TRUE(saved);
  const Scene edited = parseScene(saved->body, "saved");
  ASSERT_TRUE(edited.objects[0].goal);
  EXPECT_EQ(edited.objects[0].goal->theta, 0.5);
  const auto plan = sequencing::parsePlan(answer["plan"].dump(), "answer", edited);
  const auto report = sequencing::validatePlan(edited, plan);
  EXPECT_TRUE(report.valid()) << report.summary();
}

TEST(ViewerServer, BadRequestsAre400WithTheReason) {
  RunningViewer viewer("one_arm.yaml");
  auto garbled = viewer.client().Put("/api/goals", "{goals: ", "application/json");
  ASSERT_TRUE(garbled);
  EXPECT_EQ(garbled->status, 400);
  EXPECT_THAT(json::parse(garbled->body)["error"].get<std::string>(), HasSubstr("not valid JSON"));
  auto unknown =
      viewer.client().Put("/api/goals", R"({"goals": {"BLOK": [1, 2, 0]}})", "application/json");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 400);
  EXPECT_THAT(unknown->body, HasSubstr("did you mean 'BLOCK'"));
  auto planner =
      viewer.client().Post("/api/plan", R"({"arm_planner": "nope"})", "application/json");
  ASSERT_TRUE(planner);
  EXPECT_EQ(planner->status, 400);
}

TEST(ViewerServer, AnOccupiedPortIsAnInputError) {
  RunningViewer first("one_arm.yaml");
  ViewerSession session(first.scene(), sequencing::PipelineConfig{});
  ViewerServer second(session);
  try {
    second.bind("127.0.0.1", first.port());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot listen on 127.0.0.1:" + std::to_string(first.port())));
  }
  EXPECT_THROW(second.bind("127.0.0.1", 70000), InputError);
}

TEST(ViewerCommand, BadOptionsExitTwo) {
  const auto result =
      test::runMamp("view " + test::sourcePath("scenes/one_arm.yaml") + " --port 70000");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("70000 is not a port number"));
  const auto plan = test::runMamp("view " + test::sourcePath("scenes/one_arm.yaml") +
                                  " --plan /nonexistent/plan.json --port 0");
  EXPECT_EQ(plan.exitCode, 2) << plan.output;
  EXPECT_THAT(plan.output, HasSubstr("/nonexistent/plan.json"));
}

}  // namespace
}  // namespace mamp::viewer
