// `mamp validate scene.yaml plan.json`, run as the built program: exit 0 for a valid plan, 4 for
// an invalid one (printing each violation and a summary), 2 for bad input. The plans are stored
// under tests/data/plans (tests/sequencing/plan_validator_test.cpp checks their verdicts and can
// regenerate them).
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/documented_exit_codes.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

using test::CommandResult;
using test::runMamp;
using test::sourcePath;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

using test::kBadInput;
using test::kInvalidPlan;
using test::kSuccess;

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

std::string oneArmScene() {
  return sourcePath("tests/data/scenes/plan_one_arm.yaml");
}
std::string planPath(const std::string& name) {
  return sourcePath("tests/data/plans/" + name);
}

CommandResult validate(const std::string& scene, const std::string& plan,
                       const std::string& options = "") {
  return runMamp("validate " + quoted(scene) + " " + quoted(plan) +
                 (options.empty() ? "" : " " + options));
}

TEST(CliValidate, ValidPlanExitsZero) {
  const std::string plan = planPath("one_arm_valid.json");
  const CommandResult r = validate(oneArmScene(), plan);
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  EXPECT_THAT(r.output, HasSubstr(plan + ": valid ("));
  EXPECT_THAT(r.output, HasSubstr("): no violations\n"));
  EXPECT_THAT(r.output, Not(HasSubstr("t=")));
}

TEST(CliValidate, InvalidPlanExitsFourAndPrintsTheViolation) {
  const std::string plan = planPath("one_arm_through_fence.json");
  const CommandResult r = validate(oneArmScene(), plan);
  EXPECT_EQ(r.exitCode, kInvalidPlan) << r.output;
  EXPECT_THAT(r.output, MatchesRegex("(.|\n)*t=[0-9]+\\.[0-9][0-9]  object-obstacle collision  "
                                     "puck / fence: the object touches or overlaps the obstacle "
                                     "(at frame|between frames) [0-9]+(.|\n)*"));
  EXPECT_THAT(r.output, HasSubstr(plan + ": NOT valid ("));
  EXPECT_THAT(r.output, HasSubstr("): 1 violation: 1 object-obstacle collision\n"));
}

TEST(CliValidate, QuietPrintsTheSummaryOnly) {
  const CommandResult r = validate(oneArmScene(), planPath("one_arm_through_fence.json"), "-q");
  EXPECT_EQ(r.exitCode, kInvalidPlan) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("t=")));
  EXPECT_THAT(r.output, HasSubstr("NOT valid"));
}

TEST(CliValidate, GoalOverrideApplies) {
  // Moving the puck's goal makes the valid plan end in the wrong place.
  const CommandResult r =
      validate(oneArmScene(), planPath("one_arm_valid.json"), "--goal puck=7,2.5,0.5");
  EXPECT_EQ(r.exitCode, kInvalidPlan) << r.output;
  EXPECT_THAT(r.output, HasSubstr("final pose  puck: the last frame has it at"));
}

TEST(CliValidate, MaxViolationsLimitsThePrintedLines) {
  // Against the other goal every frame after the release would do; use a scene whose initial pose
  // differs too: two violations, one printed.
  const CommandResult r = validate(oneArmScene(), planPath("one_arm_through_fence.json"),
                                   "--goal puck=7,2.5,0.5 --max-violations 1");
  EXPECT_EQ(r.exitCode, kInvalidPlan) << r.output;
  EXPECT_THAT(r.output, HasSubstr("... and 1 more (see --max-violations)"));
  EXPECT_THAT(r.output, HasSubstr("2 violations: "));
}

TEST(CliValidate, ASparsePlanCannotHideCollisionsBehindAHugeMaxStep) {
  // The review's case: koga1992's valid plan cut down to the 22 frames around its hold changes
  // (so no object moves while its holders change), declaring "max_step": 1000. Between the frames
  // the objects pass through the corridor walls; the validator samples between frames at the
  // scene's default step whatever max_step says.
  const std::string dir = test::temporaryDirectory();
  const std::string scene = sourcePath("scenes/koga1992.yaml");
  const CommandResult planned = runMamp("plan " + quoted(scene) + " -o " + quoted(dir + "/p.json"));
  ASSERT_EQ(planned.exitCode, kSuccess) << planned.output;
  ASSERT_EQ(validate(scene, dir + "/p.json").exitCode, kSuccess);
  std::ifstream in(dir + "/p.json");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json plan = nlohmann::json::parse(text.str());
  const nlohmann::json frames = plan["frames"];
  nlohmann::json kept = nlohmann::json::array();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const bool change = (k > 0 && frames[k]["holding"] != frames[k - 1]["holding"]) ||
                        (k + 1 < frames.size() && frames[k]["holding"] != frames[k + 1]["holding"]);
    if (k == 0 || k + 1 == frames.size() || change) kept.push_back(frames[k]);
  }
  ASSERT_EQ(kept.size(), 22u);
  plan["frames"] = kept;
  plan["max_step"] = 1000;
  { std::ofstream(dir + "/sparse.json") << plan.dump(); }

  const CommandResult r = validate(scene, dir + "/sparse.json");
  EXPECT_EQ(r.exitCode, kInvalidPlan) << r.output;
  EXPECT_THAT(r.output, MatchesRegex("(.|\n)*object-obstacle collision  OBJ_[0-9] / "
                                     "corridor_[a-z]+: the object touches or overlaps the "
                                     "obstacle between frames [0-9]+ and [0-9]+(.|\n)*"));
  // Collisions only: the density claim holds, and no object moves while its holders change.
  EXPECT_THAT(r.output, MatchesRegex("(.|\n)*: NOT valid \\(22 frames, [0-9]+ states checked\\): "
                                     "[0-9]+ violations: [0-9]+ object-obstacle collision"
                                     "(, [0-9]+ (object-object|arm-arm) collision)*\n"));
}

TEST(CliValidate, MalformedJsonExitsTwoWithPosition) {
  const std::string plan = planPath("malformed.json");
  const CommandResult r = validate(oneArmScene(), plan);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(plan + ":8:"));
  EXPECT_THAT(r.output, HasSubstr("error: malformed JSON (byte "));
  EXPECT_THAT(r.output, Not(HasSubstr("valid")));
}

TEST(CliValidate, PlanForAnotherSceneExitsTwo) {
  const std::string plan = planPath("one_arm_valid.json");
  const CommandResult r = validate(sourcePath("scenes/koga1992.yaml"), plan);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(plan + ": error: scene: the plan is for scene 'plan_one_arm', "
                                         "but the scene is 'koga1992'"));
}

TEST(CliValidate, MissingPlanFileOrArgumentExitsTwo) {
  const std::string plan = test::temporaryDirectory() + "/absent.json";
  CommandResult r = validate(oneArmScene(), plan);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(plan + ": error: no such file"));
  r = runMamp("validate " + quoted(oneArmScene()));
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("plan"));
}

}  // namespace
}  // namespace mamp
