// `mamp validate scene.yaml plan.json`, run as the built program: exit 0 for a valid plan, 4 for
// an invalid one (printing each violation and a summary), 2 for bad input. The plans are stored
// under tests/data/plans (tests/sequencing/plan_validator_test.cpp checks their verdicts and can
// regenerate them).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace mamp {
namespace {

using test::CommandResult;
using test::runMamp;
using test::sourcePath;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

constexpr int kSuccess = 0;
constexpr int kBadInput = 2;
constexpr int kInvalidPlan = 4;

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
