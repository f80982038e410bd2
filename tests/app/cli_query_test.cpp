// `mamp query` and `mamp planners` end to end: what they print, exit codes, bad options, the
// drawing, and repeatable runs in separate processes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "support/test_paths.h"

namespace mamp::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string koga() {
  return sourcePath("scenes/koga1992.yaml");
}

std::string lineStarting(const std::string& output, const std::string& prefix) {
  const auto at = output.find("\n" + prefix);
  if (at == std::string::npos) return "";
  return output.substr(at + 1, output.find('\n', at + 1) - at - 1);
}

TEST(CliQuery, SolvesAndReportsTheFigures) {
  const auto r = runMamp("query " + koga() + " --object OBJ_3");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("OBJ_3 (others at initial) with pf"));
  EXPECT_THAT(r.output, HasSubstr("status   solved"));
  EXPECT_THAT(r.output, HasSubstr("length   raw "));
  EXPECT_THAT(r.output, HasSubstr("expanded "));
}

TEST(CliQuery, ProvedInfeasibleExitsOne) {
  const auto r = runMamp("query " + koga() + " --object OBJ_3 --others goal");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("proved infeasible"));
  // The proof was the C-space NF1's wave from the goal missing the start.
  EXPECT_THAT(lineStarting(r.output, "search"), HasSubstr("but not the start's"));
  // Flooded on its own, the proof builds no NF1 and says nothing of one.
  const auto flooded =
      runMamp("query " + koga() + " --object OBJ_3 --others goal --param cspace_nf1=0");
  EXPECT_EQ(flooded.exitCode, 1) << flooded.output;
  EXPECT_THAT(lineStarting(flooded.output, "search"), Not(HasSubstr("C-space NF1")));
}

TEST(CliQuery, RepeatsForTheSameSeedInSeparateProcesses) {
  const std::string command = "query " + koga() + " --object OBJ_3 --planner RRTConnect --seed 5";
  const auto first = runMamp(command), second = runMamp(command);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_FALSE(lineStarting(first.output, "length").empty());
  EXPECT_EQ(lineStarting(first.output, "length"), lineStarting(second.output, "length"));
  EXPECT_EQ(lineStarting(first.output, "expanded"), lineStarting(second.output, "expanded"));
}

TEST(CliQuery, DrawsThePath) {
  const std::string out = temporaryDirectory() + "/path.png";
  const auto r = runMamp("query " + koga() + " --object OBJ_3 -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(out, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(CliQuery, BadOptionsExitTwoBeforePlanning) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--object OBJ_9", "did you mean 'OBJ_"},
      {"--object OBJ_3 --planner RRTConect", "did you mean 'RRTConnect'"},
      {"--object OBJ_3 --param bogus=1", "Valid parameters"},
      {"--object OBJ_3 --param theta_cells", "expected key=value"},
      {"--object OBJ_3 --param theta_cells=64abc", "expected a number"},
      {"--object OBJ_3 --param theta_cells=-5", "at least 0"},
      {"--object OBJ_3 --time-limit nan", "expected a finite number"},
      {"--object OBJ_3 --others sometimes", "--others"},
      {"--object OBJ_3 -o /nonexistent/folder/path.png", "does not exist"},
      {"--object OBJ_3 -o path.jpg", "ending in .png or .svg"},
  };
  for (const auto& [options, message] : cases) {
    SCOPED_TRACE(options);
    const auto r = runMamp("query " + koga() + " " + options);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(message));
    EXPECT_THAT(r.output, ::testing::Not(HasSubstr("status")));
  }
}

TEST(CliPlanners, ListsEveryPlannerWithItsParameters) {
  const auto r = runMamp("planners");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name :
       {"pf", "RRT", "RRTConnect", "RRTstar", "PRM", "PRMstar", "LazyPRM", "KPIECE1", "BKPIECE1",
        "LBKPIECE1", "EST", "BiEST", "SBL", "BITstar", "FMT"}) {
    const std::string text = "\n" + r.output;
    const bool listed = text.find("\n" + std::string(name) + "\n") != std::string::npos ||
                        text.find("\n" + std::string(name) + "  [") != std::string::npos;
    EXPECT_TRUE(listed) << name;
  }
  EXPECT_THAT(r.output, HasSubstr("theta_cells = 32"));
  EXPECT_THAT(r.output, HasSubstr("range = 0"));
}

}  // namespace
}  // namespace mamp::test
