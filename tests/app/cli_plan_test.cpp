// `mamp plan` end to end: exit codes, the summary it prints, the plan it writes (which must pass
// `mamp validate`), and repeatable runs in separate processes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/test_paths.h"

namespace mamp::test {
namespace {

std::string scene(const std::string& name) {
  return sourcePath("scenes/" + name);
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

TEST(CliPlan, WritesAPlanThatValidates) {
  const std::string out = temporaryDirectory() + "/plan.json";
  const auto planned = runMamp("plan " + scene("handoff.yaml") + " -o " + out);
  ASSERT_EQ(planned.exitCode, 0) << planned.output;
  EXPECT_NE(planned.output.find("sequence    BLOCK"), std::string::npos) << planned.output;
  EXPECT_NE(planned.output.find("handoff"), std::string::npos) << planned.output;
  EXPECT_NE(planned.output.find("object queries planned"), std::string::npos);
  EXPECT_NE(planned.output.find("makespan"), std::string::npos);
  const auto validated = runMamp("validate " + scene("handoff.yaml") + " " + out);
  EXPECT_EQ(validated.exitCode, 0) << validated.output;
  const auto plan = readJson(out);
  EXPECT_EQ(plan["format"], "mamp-plan/1");
  EXPECT_EQ(plan["sequence"], nlohmann::json::array({"BLOCK"}));
}

TEST(CliPlan, ExitsOneWithTheReasonWhenNoPlanExists) {
  const auto result = runMamp("plan " + scene("no_solution.yaml"));
  EXPECT_EQ(result.exitCode, 1) << result.output;
  EXPECT_NE(result.output.find("fail at sequencing"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("BLOCK"), std::string::npos);
  EXPECT_NE(result.output.find("proved infeasible"), std::string::npos);
}

TEST(CliPlan, ExitsThreeWhenAPreliminaryCheckFails) {
  const auto result = runMamp("plan " + sourcePath("tests/data/scenes/goal_hits_obstacle.yaml"));
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(result.output.find("goal collision-free"), std::string::npos) << result.output;
}

TEST(CliPlan, ExitsTwoOnABadConfiguration) {
  const std::string dir = temporaryDirectory();
  { std::ofstream(dir + "/bad.yaml") << "object_planner: {type: RRTConnect, rnage: 1}\n"; }
  const auto result = runMamp("plan " + scene("one_arm.yaml") + " --config " + dir + "/bad.yaml");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find(dir + "/bad.yaml:1:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("did you mean 'range'"), std::string::npos) << result.output;
  EXPECT_EQ(runMamp("plan " + scene("one_arm.yaml") + " --seed 0").exitCode, 2);
  EXPECT_EQ(runMamp("plan " + scene("one_arm.yaml") + " --time-limit -3").exitCode, 2);
}

TEST(CliPlan, NoParallelizeGivesTheSequentialPlan) {
  const std::string dir = temporaryDirectory();
  const auto sequential =
      runMamp("plan " + scene("handoff.yaml") + " --no-parallelize -o " + dir + "/s.json");
  ASSERT_EQ(sequential.exitCode, 0) << sequential.output;
  const auto parallel = runMamp("plan " + scene("handoff.yaml") + " -o " + dir + "/p.json");
  ASSERT_EQ(parallel.exitCode, 0) << parallel.output;
  const auto s = readJson(dir + "/s.json"), p = readJson(dir + "/p.json");
  EXPECT_DOUBLE_EQ(s["makespan"].get<double>(), s["stats"]["sequential_makespan"].get<double>());
  EXPECT_LT(p["makespan"].get<double>(), s["makespan"].get<double>());
  EXPECT_NE(parallel.output.find("overlap"), std::string::npos) << parallel.output;
  EXPECT_EQ(runMamp("validate " + scene("handoff.yaml") + " " + dir + "/s.json").exitCode, 0);
  EXPECT_EQ(runMamp("validate " + scene("handoff.yaml") + " " + dir + "/p.json").exitCode, 0);
}

TEST(CliPlan, RepeatsExactlyForTheSameSeedInSeparateProcesses) {
  const std::string dir = temporaryDirectory();
  const std::string args =
      "plan " + scene("koga1992.yaml") + " --config " + sourcePath("configs/rrtconnect.yaml");
  ASSERT_EQ(runMamp(args + " --seed 7 -o " + dir + "/a.json").exitCode, 0);
  ASSERT_EQ(runMamp(args + " --seed 7 -o " + dir + "/b.json").exitCode, 0);
  auto a = readJson(dir + "/a.json"), b = readJson(dir + "/b.json");
  EXPECT_EQ(a["frames"], b["frames"]);
  EXPECT_EQ(a["events"], b["events"]);
  EXPECT_EQ(a["sequence"], b["sequence"]);
}

}  // namespace
}  // namespace mamp::test
