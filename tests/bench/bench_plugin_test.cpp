// A suite naming plugin planners: their runs reach the logs, results and the Planner Arena
// database like a built-in planner's; a planner whose path goes through a wall counts no
// success, and one that throws neither crashes the benchmark nor counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/test_paths.h"

namespace mamp::test {
namespace {

namespace fs = std::filesystem;

std::string pythonOutput(const std::string& code) {
  const std::string script = temporaryDirectory() + "/check.py";
  std::ofstream(script) << code;
  FILE* pipe = popen(("python3 " + script + " 2>&1").c_str(), "r");
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

TEST(BenchPlugin, PluginPlannersAreBenchmarkedAndLiarsCountNoSuccess) {
  const std::string dir = temporaryDirectory();
  std::ofstream(dir + "/suite.yaml") << "name: plugins\nkind: ompl\nruns: 2\ntime_limit: 5\n"
                                        "planners: [astar, wall_walker, throws_logic_error]\n"
                                        "queries:\n  - {scene: " +
                                            sourcePath("scenes/koga1992.yaml") +
                                            ", object: OBJ_2, label: koga OBJ_2}\n";
  const auto r = runMamp("bench " + dir + "/suite.yaml -o " + dir + "/out -q --no-plots --plugin " +
                         testPlugin("mamp_astar") + " --plugin " + testPlugin("mamp_test_broken"));
  ASSERT_EQ(r.exitCode, 0) << r.output;

  std::ifstream in(dir + "/out/results.json");
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["queries"].size(), 1u);
  const auto& planners = json["queries"][0]["planners"];
  ASSERT_EQ(planners.size(), 3u);
  std::map<std::string, int> solved, runs;
  for (const auto& p : planners)
    for (const auto& run : p["runs"]) {
      ++runs[p["label"]];
      solved[p["label"]] += run["solved"].get<bool>();
    }
  EXPECT_EQ(runs["astar"], 2);
  EXPECT_EQ(solved["astar"], 2);
  EXPECT_EQ(runs["wall_walker"], 2);
  EXPECT_EQ(solved["wall_walker"], 0);  // its straight path is blocked
  EXPECT_EQ(planners[1]["runs"][0]["status"], "rejected path");
  EXPECT_EQ(solved["throws_logic_error"], 0);

  const std::string db = dir + "/out/benchmark.db";
  ASSERT_TRUE(fs::exists(db)) << r.output;
  const std::string counts = pythonOutput(
      "import sqlite3\ndb = sqlite3.connect('" + db +
      "')\n"
      "for name, n in db.execute('select plannerConfigs.name, count(*) from runs join "
      "plannerConfigs on runs.plannerid = plannerConfigs.id group by plannerConfigs.name "
      "order by plannerConfigs.name'):\n"
      "    print(name, n)\n");
  EXPECT_NE(counts.find("geometric_astar 2"), std::string::npos) << counts;
  EXPECT_NE(counts.find("geometric_wall_walker 2"), std::string::npos) << counts;
}

}  // namespace
}  // namespace mamp::test
