// `mamp check` and `mamp render`, run as the built program: exit codes (0 success, 2 bad input,
// 3 a preliminary check failed; never a signal or an internal error), what they print and what
// they write.
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/documented_exit_codes.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

using test::CommandResult;
using test::runMamp;
using test::sourcePath;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

using test::kBadInput;
using test::kCheckFailed;
using test::kInternalError;
using test::kSuccess;

/// A path for the shell, single-quoted.
std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

std::string scenePath(const std::string& name) {
  return sourcePath("tests/data/scenes/" + name);
}
std::string badPath(const std::string& name) {
  return sourcePath("tests/data/bad/" + name);
}
std::string koga() {
  return sourcePath("scenes/koga1992.yaml");
}

CommandResult check(const std::string& scene, const std::string& options = "") {
  return runMamp("check " + quoted(scene) + (options.empty() ? "" : " " + options));
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The program ran to completion (no signal) and did not report an internal error.
void expectCleanExit(const CommandResult& r) {
  EXPECT_NE(r.exitCode, -1) << "killed by a signal:\n" << r.output;
  EXPECT_LT(r.exitCode, 128) << "killed by a signal:\n" << r.output;
  EXPECT_NE(r.exitCode, kInternalError) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("internal error")));
}

// Width and height from a PNG's IHDR chunk (big-endian, right after the 8-byte signature and the
// chunk's length and type).
std::pair<unsigned, unsigned> pngSize(const std::string& png) {
  const auto word = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  if (png.size() < 24 || png.compare(12, 4, "IHDR") != 0) return {0, 0};
  return {word(16), word(20)};
}

const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

// ---------------------------------------------------------------------------------------------
// mamp check

TEST(CliCheck, Koga1992PassesAndPrintsEveryCheck) {
  const CommandResult r = check(koga());
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  EXPECT_THAT(r.output, HasSubstr("  ok    arms: rest configurations collision-free\n"));
  for (const std::string object : {"OBJ_1", "OBJ_2", "OBJ_3"}) {
    for (const std::string placement : {"initial", "goal"}) {
      for (const std::string what : {"inside workspace", "collision-free", "graspable"}) {
        EXPECT_THAT(r.output, HasSubstr("  ok    " + object + ": " + placement + " " + what + "\n"))
            << r.output;
      }
    }
  }
  EXPECT_THAT(r.output, Not(HasSubstr("FAIL")));
  EXPECT_THAT(r.output, HasSubstr("koga1992.yaml: all 19 preliminary checks passed"));
}

TEST(CliCheck, GoalOverlappingAnObstacleFailsNamingObjectCheckAndObstacle) {
  const CommandResult r = check(scenePath("goal_hits_obstacle.yaml"));
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output, HasSubstr("FAIL  box: goal collision-free -- overlaps obstacle 'pillar'"));
  // Only that check fails: the goal is inside the workspace and reachable.
  EXPECT_THAT(r.output, HasSubstr("ok    box: goal inside workspace"));
  EXPECT_THAT(r.output, HasSubstr("ok    box: goal graspable"));
  EXPECT_THAT(r.output, HasSubstr("goal_hits_obstacle.yaml: 1 of 7 preliminary checks failed"));
}

TEST(CliCheck, GoalOutOfEveryArmsReachFailsGraspable) {
  const CommandResult r = check(scenePath("goal_unreachable.yaml"));
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("FAIL  box: goal graspable -- no arm reaches any of its grasp points"));
  EXPECT_THAT(r.output, HasSubstr("ok    box: initial graspable"));
  EXPECT_THAT(r.output, HasSubstr("1 of 7 preliminary checks failed"));
}

TEST(CliCheck, TwoArmObjectWhoseGoalOnlyOneArmReachesFailsGraspable) {
  const CommandResult r = check(scenePath("two_arm_goal_one_arm.yaml"));
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output, HasSubstr("FAIL  bar: goal graspable -- no two distinct arms reach"));
  // Both arms reach it at its initial pose, and one arm suffices for the one-arm puck nearby.
  EXPECT_THAT(r.output, HasSubstr("ok    bar: initial graspable"));
  EXPECT_THAT(r.output, HasSubstr("ok    puck: goal graspable"));
  EXPECT_THAT(r.output, HasSubstr("1 of 13 preliminary checks failed"));
}

TEST(CliCheck, QuietPrintsOnlyTheFailures) {
  const CommandResult r = check(scenePath("goal_hits_obstacle.yaml"), "--quiet");
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output, HasSubstr("FAIL  box: goal collision-free"));
  EXPECT_THAT(r.output, Not(HasSubstr(" ok ")));
}

TEST(CliCheck, MissingGoalFailsGoalDefined) {
  const CommandResult r = check(scenePath("no_goal.yaml"));
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output, HasSubstr("FAIL  box: goal defined -- no goal pose given"));
}

TEST(CliCheck, MalformedFileExitsTwoWithFileLineColumn) {
  const std::string path = badPath("syntax_error.yaml");
  const CommandResult r = check(path);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  // The under-indented 'arms_required' on line 7, column 4.
  EXPECT_THAT(r.output, HasSubstr(path + ":7:4: error: malformed YAML"));
  EXPECT_THAT(r.output, Not(HasSubstr("preliminary checks")));
}

TEST(CliCheck, UnknownKeyExitsTwoWithSuggestion) {
  const std::string path = badPath("unknown_key.yaml");
  const CommandResult r = check(path);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(path + ":6:5: error: unknown key 'polgon' in an object; "
                                         "did you mean 'polygon'?"));
}

TEST(CliCheck, InvalidPolygonExitsTwo) {
  const std::string path = badPath("bow_tie.yaml");
  const CommandResult r = check(path);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr(path + ":6:14: error: obstacle 'tie' polygon is self-intersecting"));
}

TEST(CliCheck, MissingFileExitsTwoNamingIt) {
  const std::string path = test::temporaryDirectory() + "/absent.yaml";
  const CommandResult r = check(path);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(path + ": error: no such file"));
}

TEST(CliCheck, UnknownOptionExitsTwo) {
  const CommandResult r = check(koga(), "--frobnicate");
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--frobnicate"));
  EXPECT_THAT(r.output, Not(HasSubstr("preliminary checks")));
}

TEST(CliCheck, MissingSceneArgumentOrCommandExitsTwo) {
  CommandResult r = runMamp("check");
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("scene"));
  r = runMamp("");
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("subcommand"));
}

TEST(CliCheck, HelpExitsZero) {
  const CommandResult r = runMamp("check --help");
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--goal"));
}

// ---------------------------------------------------------------------------------------------
// --goal NAME=x,y,theta

TEST(CliCheckGoal, OverrideMovesTheGoalOntoAnObstacle) {
  // OBJ_1's goal moved onto block_a (x 9.5..12.5, y 1.5..4.5).
  const CommandResult r = check(koga(), "--goal OBJ_1=11,3,0");
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("FAIL  OBJ_1: goal collision-free -- overlaps obstacle 'block_a'"));
  EXPECT_THAT(r.output, HasSubstr("ok    OBJ_3: goal collision-free"));
}

TEST(CliCheckGoal, OverrideMovesTheGoalClearOfTheObstacle) {
  const CommandResult r = check(scenePath("goal_hits_obstacle.yaml"), "--goal box=8,5,0");
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  EXPECT_THAT(r.output, HasSubstr("ok    box: goal collision-free"));
  EXPECT_THAT(r.output, HasSubstr("all 7 preliminary checks passed"));
}

TEST(CliCheckGoal, OverrideSuppliesAMissingGoalAndIsRepeatable) {
  CommandResult r = check(scenePath("no_goal.yaml"), "--goal box=8,5,0");
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  EXPECT_THAT(r.output, HasSubstr("ok    box: goal graspable"));
  // The last of several goals for one object wins; goals for two objects both apply.
  r = check(scenePath("no_goal.yaml"), "--goal box=6.5,5,0 --goal box=8,5,0");
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  r = check(koga(), "--goal OBJ_1=11,3,0 --goal OBJ_3=11,3.2,0");
  EXPECT_EQ(r.exitCode, kCheckFailed) << r.output;
  EXPECT_THAT(r.output, HasSubstr("FAIL  OBJ_1: goal collision-free"));
  EXPECT_THAT(r.output, HasSubstr("FAIL  OBJ_3: goal collision-free"));
}

TEST(CliCheckGoal, UnknownObjectNameExitsTwoWithSuggestion) {
  const CommandResult r = check(koga(), "--goal OBJ_9=1,2,3");
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--goal: error: 'OBJ_9=1,2,3': no object named 'OBJ_9'"));
  EXPECT_THAT(r.output, HasSubstr("did you mean 'OBJ_"));
  EXPECT_THAT(r.output, Not(HasSubstr("preliminary checks")));
}

// Each malformed NAME=x,y,theta runs the program once, as its own test.
class CliCheckGoalBadFormat : public ::testing::TestWithParam<const char*> {};

TEST_P(CliCheckGoalBadFormat, ExitsTwoSayingWhatWasExpected) {
  const std::string spec = GetParam();
  const CommandResult r = check(koga(), "--goal " + quoted(spec));
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--goal: error: '" + spec + "': expected"));
  EXPECT_THAT(r.output, Not(HasSubstr("preliminary checks")));
}

INSTANTIATE_TEST_SUITE_P(Specs, CliCheckGoalBadFormat,
                         ::testing::Values("OBJ_1", "OBJ_1=", "OBJ_1=1,2", "OBJ_1=1,2,3,4",
                                           "OBJ_1=a,b,c", "OBJ_1=1;2;3", "OBJ_1=1x2x3",
                                           "OBJ_1=1,,2"));

TEST(CliCheckGoal, GoalOutsideTheWorkspaceExitsTwo) {
  const CommandResult r = check(koga(), "--goal OBJ_1=19.9,7,0");
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("'OBJ_1=19.9,7,0': the goal puts the object (partly) outside"));
}

// ---------------------------------------------------------------------------------------------
// mamp render

TEST(CliRender, WritesAPng) {
  const std::string out = test::temporaryDirectory() + "/koga.png";
  const CommandResult r = runMamp("render " + quoted(koga()) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote " + out));
  const std::string png = readFile(out);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_THAT(png, StartsWith(kPngSignature));
  // The koga1992 workspace is 20 x 14: the picture is wider than high.
  const auto [width, height] = pngSize(png);
  EXPECT_GT(width, height);
  EXPECT_GT(height, 0u);
}

TEST(CliRender, WidthOptionScalesThePicture) {
  const std::string dir = test::temporaryDirectory();
  ASSERT_EQ(runMamp("render " + quoted(koga()) + " -o " + quoted(dir + "/big.png")).exitCode, 0);
  ASSERT_EQ(runMamp("render " + quoted(koga()) + " --width 400 -o " + quoted(dir + "/small.png"))
                .exitCode,
            0);
  const auto big = pngSize(readFile(dir + "/big.png"));
  const auto small = pngSize(readFile(dir + "/small.png"));
  EXPECT_GT(small.first, 400u);
  EXPECT_LT(small.first, 500u);
  EXPECT_GT(big.first, 2 * small.first);
}

TEST(CliRender, WritesAnSvg) {
  const std::string out = test::temporaryDirectory() + "/koga.svg";
  const CommandResult r = runMamp("render " + quoted(koga()) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  const std::string svg = readFile(out);
  EXPECT_THAT(svg, StartsWith("<?xml"));
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("</svg>"));
}

TEST(CliRender, UsesGoalOverrides) {
  const std::string dir = test::temporaryDirectory();
  CommandResult r = runMamp("render " + quoted(scenePath("no_goal.yaml")) +
                            " --goal box=8,5,0 -o " + quoted(dir + "/goal.svg"));
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  r = runMamp("render " + quoted(scenePath("no_goal.yaml")) + " -o " + quoted(dir + "/none.svg"));
  EXPECT_EQ(r.exitCode, kSuccess) << r.output;
  // The goal is drawn as an extra (dashed) outline.
  EXPECT_GT(readFile(dir + "/goal.svg").size(), readFile(dir + "/none.svg").size());
  r = runMamp("render " + quoted(koga()) + " --goal nothing=1,1,0 -o " + quoted(dir + "/x.png"));
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no object named 'nothing'"));
}

TEST(CliRender, UnwritablePathFailsCleanlyNamingThePath) {
  for (const std::string out : {"/nonexistent/dir/x.png", "/nonexistent/dir/x.svg"}) {
    SCOPED_TRACE(out);
    const CommandResult r = runMamp("render " + quoted(koga()) + " -o " + out);
    expectCleanExit(r);
    EXPECT_EQ(r.exitCode, kBadInput) << r.output;
    EXPECT_THAT(r.output, HasSubstr(out));
    EXPECT_THAT(r.output, HasSubstr("cannot"));
    EXPECT_THAT(r.output, Not(HasSubstr("wrote")));
  }
}

TEST(CliRender, DirectoryAsOutputFailsCleanly) {
  const std::string dir = test::temporaryDirectory();
  const CommandResult r = runMamp("render " + quoted(koga()) + " -o " + quoted(dir));
  expectCleanExit(r);
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir));
}

TEST(CliRender, MalformedSceneExitsTwoAndWritesNothing) {
  const std::string out = test::temporaryDirectory() + "/bad.png";
  const std::string path = badPath("syntax_error.yaml");
  const CommandResult r = runMamp("render " + quoted(path) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(path + ":7:4: error:"));
  EXPECT_FALSE(std::ifstream(out).good());
}

TEST(CliRender, MissingOutputOptionExitsTwo) {
  const CommandResult r = runMamp("render " + quoted(koga()));
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--output is required"));
}

TEST(CliRender, WidthOutOfRangeExitsTwo) {
  const std::string out = test::temporaryDirectory() + "/w.png";
  const CommandResult r = runMamp("render " + quoted(koga()) + " --width 5 -o " + quoted(out));
  EXPECT_EQ(r.exitCode, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--width"));
  EXPECT_FALSE(std::ifstream(out).good());
}

}  // namespace
}  // namespace mamp
