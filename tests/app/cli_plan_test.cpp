// `mamp plan` end to end: exit codes, the summary it prints, the plan it writes (which must pass
// `mamp validate`), and repeatable runs in separate processes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/test_paths.h"

namespace mamp::test {
namespace {

std::string scene(const std::string& name) {
  return sourcePath("scenes/" + name);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json readJson(const std::string& path) {
  return nlohmann::json::parse(readText(path));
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
  EXPECT_NE(result.output.find("no plan exists"), std::string::npos);
  EXPECT_NE(result.output.find("[proved]"), std::string::npos);
}

TEST(CliPlan, ADeadSetMetAgainIsListedOnceAsAReplayOfItsProof) {
  // BLOCK's goal is sealed: every one of the 24 sequences fails at BLOCK's step. {BLOCK, C} is
  // shown dead under "B, A" last (rejections 3 and 4), then met again under "A, B".
  const auto result =
      runMamp("plan " + sourcePath("tests/data/scenes/sealed_goal_among_others.yaml"));
  EXPECT_EQ(result.exitCode, 1) << result.output;
  EXPECT_NE(result.output.find("24 sequences considered"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("no plan exists"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("  3. [proved]    1 sequence ending B, A fail at sequencing: BLOCK "
                               "with {C} at their goals"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("  8. [proved]    2 sequences ending A, B fail: {BLOCK, C} placed "
                               "first: no order of them is valid, as rejections 3 to 4 showed"),
            std::string::npos)
      << result.output;
}

TEST(CliPlan, ExitsFiveWhenTheSearchTimeLimitStopsTheSearch) {
  // The same scene proves "no plan exists" without a limit; stopped, it proves nothing.
  const std::string dir = temporaryDirectory();
  { std::ofstream(dir + "/short.yaml") << "search_time_limit: 1e-9\n"; }
  { std::ofstream(dir + "/negative.yaml") << "search_time_limit: -1\n"; }
  { std::ofstream(dir + "/huge.yaml") << "search_time_limit: 1e12\n"; }  // no clock overflow
  const std::string sealed = sourcePath("tests/data/scenes/sealed_goal_among_others.yaml");
  const auto stopped = runMamp("plan " + sealed + " --config " + dir + "/short.yaml");
  EXPECT_EQ(stopped.exitCode, 5) << stopped.output;
  EXPECT_NE(stopped.output.find("no plan found: the search stopped at its time limit"),
            std::string::npos)
      << stopped.output;
  EXPECT_EQ(stopped.output.find("no plan exists"), std::string::npos) << stopped.output;
  const auto unbounded = runMamp("plan " + sealed + " --config " + dir + "/huge.yaml");
  EXPECT_EQ(unbounded.exitCode, 1) << unbounded.output;
  EXPECT_NE(unbounded.output.find("no plan exists"), std::string::npos) << unbounded.output;
  const auto refused = runMamp("plan " + sealed + " --config " + dir + "/negative.yaml");
  EXPECT_EQ(refused.exitCode, 2) << refused.output;
  EXPECT_NE(refused.output.find(dir + "/negative.yaml:1:"), std::string::npos) << refused.output;
}

TEST(CliPlan, RefusesAParallelizerThreadCountThatIsNotAWholeNumberInRange) {
  const std::string dir = temporaryDirectory();
  for (const char* bad : {"-1", "1.5", "257", "many"}) {
    { std::ofstream(dir + "/threads.yaml") << "parallelizer_threads: " << bad << "\n"; }
    const auto refused =
        runMamp("plan " + scene("koga1992.yaml") + " --config " + dir + "/threads.yaml");
    EXPECT_EQ(refused.exitCode, 2) << bad << ": " << refused.output;
    EXPECT_NE(refused.output.find(dir + "/threads.yaml:1:"), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find("parallelizer_threads"), std::string::npos) << refused.output;
  }
  { std::ofstream(dir + "/one.yaml") << "parallelizer_threads: 1\n"; }
  const auto planned = runMamp("plan " + scene("koga1992.yaml") + " --config " + dir +
                               "/one.yaml -o " + dir + "/p.json");
  EXPECT_EQ(planned.exitCode, 0) << planned.output;
}

TEST(CliPlan, ExitsFiveWhenNoPlanIsFoundButNotEveryFailureIsProved) {
  // RRTConnect cannot prove that BLOCK's sealed goal is out of reach; it only times out.
  const auto result = runMamp("plan " + scene("no_solution.yaml") + " --config " +
                              sourcePath("configs/rrtconnect.yaml") + " --time-limit 0.2");
  EXPECT_EQ(result.exitCode, 5) << result.output;
  EXPECT_NE(result.output.find("no plan found"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("[not found]"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("no plan exists"), std::string::npos) << result.output;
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

TEST(CliPlan, ABadPlannerTimeScaleInTheEnvironmentExitsTwo) {
  const char* saved = std::getenv("MAMP_TIME_SCALE");
  const std::string previous = saved ? saved : "";
  setenv("MAMP_TIME_SCALE", "0.5", 1);  // below 1 would shorten every limit: refused
  const auto result = runMamp("plan " + scene("one_arm.yaml"));
  if (saved)
    setenv("MAMP_TIME_SCALE", previous.c_str(), 1);
  else
    unsetenv("MAMP_TIME_SCALE");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("MAMP_TIME_SCALE"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("from 1 to 1000, found '0.5'"), std::string::npos) << result.output;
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
  // The files are identical byte for byte (stats included), and valid.
  const std::string a = readText(dir + "/a.json"), b = readText(dir + "/b.json");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the two plan files differ";
  for (const char* file : {"/a.json", "/b.json"}) {
    const auto validated = runMamp("validate " + scene("koga1992.yaml") + " " + dir + file);
    EXPECT_EQ(validated.exitCode, 0) << validated.output;
    EXPECT_NE(validated.output.find("): no violations"), std::string::npos) << validated.output;
  }
  EXPECT_EQ(readJson(dir + "/a.json")["stats"]["seed"], 7);
}

TEST(CliPlan, WritesTheMaxJointSpeedItPlannedWith) {
  const std::string dir = temporaryDirectory();
  { std::ofstream(dir + "/slow.yaml") << "max_joint_speed: 0.5\n"; }
  const auto planned = runMamp("plan " + scene("parallel_arms.yaml") + " --config " + dir +
                               "/slow.yaml -o " + dir + "/p.json");
  ASSERT_EQ(planned.exitCode, 0) << planned.output;
  EXPECT_EQ(readJson(dir + "/p.json")["max_joint_speed"], 0.5);
  const auto validated = runMamp("validate " + scene("parallel_arms.yaml") + " " + dir + "/p.json");
  EXPECT_EQ(validated.exitCode, 0) << validated.output;
  // Claiming a lower speed than the plan was timed for makes it invalid.
  auto plan = readJson(dir + "/p.json");
  plan["max_joint_speed"] = 0.4;
  { std::ofstream(dir + "/fast.json") << plan.dump(); }
  const auto tooFast =
      runMamp("validate " + scene("parallel_arms.yaml") + " " + dir + "/fast.json");
  EXPECT_EQ(tooFast.exitCode, 4) << tooFast.output;
  EXPECT_NE(tooFast.output.find("joint speed"), std::string::npos) << tooFast.output;
}

}  // namespace
}  // namespace mamp::test
