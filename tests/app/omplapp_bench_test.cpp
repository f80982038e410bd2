// `mamp bench PROBLEM.cfg` (app/cli/omplapp_bench.h, app/import/omplapp_planners.h): an OMPL.app
// problem's own benchmark, its [benchmark] settings and [planner] list with pf added, planners
// mamp cannot run listed with the reason, and the outputs of a suite (logs, Planner Arena
// database, report, plots). On the hand-made problems of tests/data/omplapp.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/omplapp_test_support.h"
#include "import/omplapp_cfg.h"
#include "import/omplapp_planners.h"

namespace mamp {
namespace {

namespace fs = std::filesystem;
using test::omplappData;
using test::quoted;
using test::runMamp;
using ::testing::HasSubstr;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const import::MappedPlanner* byLabel(const std::vector<import::MappedPlanner>& planners,
                                     const std::string& label) {
  for (const auto& p : planners)
    if (p.label == label) return &p;
  return nullptr;
}

TEST(OmplAppPlanners, MapToMampPlannersOrSayWhyNot) {
  const auto mapped =
      import::mapOmplAppPlanners(import::readOmplAppConfig(omplappData("full_format.cfg")));
  ASSERT_EQ(mapped.size(), 10u);  // pf and the cfg's 9 instances
  EXPECT_EQ(mapped[0].label, "pf");
  EXPECT_EQ(mapped[1].label, "PRM");
  EXPECT_EQ(mapped[1].spec.type, "PRM");
  EXPECT_TRUE(mapped[1].notRun.empty());
  const auto* rrtStar = byLabel(mapped, "RRT*");
  ASSERT_NE(rrtStar, nullptr);
  EXPECT_EQ(rrtStar->spec.type, "RRTstar");
  EXPECT_TRUE(rrtStar->notRun.empty());
  const auto* kpiece = byLabel(mapped, "KPIECE1");
  ASSERT_NE(kpiece, nullptr);
  ASSERT_EQ(kpiece->spec.params.size(), 1u);
  EXPECT_EQ(kpiece->spec.params[0].key, "range");
  EXPECT_EQ(kpiece->spec.params[0].value, "2.5");
  EXPECT_TRUE(kpiece->notRun.empty()) << kpiece->notRun;
  // Not run, each with its reason.
  EXPECT_THAT(byLabel(mapped, "lbtrrt")->notRun, HasSubstr("publishes its solution only at"));
  EXPECT_THAT(byLabel(mapped, "APS1")->notRun, HasSubstr("AnytimePathShortening"));
  EXPECT_THAT(byLabel(mapped, "APS4")->notRun, HasSubstr("AnytimePathShortening"));
  EXPECT_THAT(byLabel(mapped, "RRT*prune")->notRun, HasSubstr("no parameter 'prune'"));
  EXPECT_THAT(byLabel(mapped, "RRT*prune")->notRun, HasSubstr("line 44"));
  EXPECT_THAT(byLabel(mapped, "sycloprrt")->notRun, HasSubstr("control-based"));
  EXPECT_THAT(byLabel(mapped, "foo")->notRun, HasSubstr("knows no planner 'foo'"));

  // Unlabelled instances of one planner get distinct labels.
  const std::string dir = test::temporaryDirectory();
  const auto twice = import::mapOmplAppPlanners(import::readOmplAppConfig(test::writeFile(
      dir, "twice.cfg",
      readText(omplappData("offset_robot.cfg")) + "rrtconnect=\nrrtconnect.range=1\n")));
  ASSERT_EQ(twice.size(), 4u);
  EXPECT_EQ(twice[1].label, "RRTConnect");
  EXPECT_EQ(twice[3].label, "RRTConnect (2)");
  EXPECT_EQ(twice[3].spec.params.size(), 1u);
}

/// The outputs of a bench run in `out`, checked against the cfg's planners.
void expectBenchOutputs(const std::string& out, int runs, double timeLimit) {
  ASSERT_TRUE(fs::exists(fs::path(out) / "omplapp_OffsetBench.log"));
  ASSERT_TRUE(fs::exists(fs::path(out) / "omplapp" / "offset_robot_bench.yaml"));
  const auto json = nlohmann::json::parse(readText(fs::path(out) / "results.json"));
  EXPECT_EQ(json["suite"], "OffsetBench");
  EXPECT_EQ(json["runs"], runs);
  EXPECT_EQ(json["time_limit"], timeLimit);
  EXPECT_EQ(json["memory_limit"], 1000.0);
  ASSERT_EQ(json["queries"].size(), 1u);
  const auto& planners = json["queries"][0]["planners"];
  ASSERT_EQ(planners.size(), 7u);  // pf and the cfg's 6 instances
  int ran = 0;
  for (const auto& p : planners) {
    if (!p["unsupported"].get<std::string>().empty()) {
      EXPECT_TRUE(p["runs"].empty());
      continue;
    }
    ++ran;
    ASSERT_EQ(p["runs"].size(), static_cast<std::size_t>(runs)) << p["label"];
    for (const auto& r : p["runs"]) EXPECT_TRUE(r["solved"].get<bool>()) << p["label"];
  }
  EXPECT_EQ(ran, 3);  // pf, RRTConnect, KPIECE1
  ASSERT_TRUE(fs::exists(fs::path(out) / "benchmark.db"));
  const std::string report = readText(fs::path(out) / "report.md");
  EXPECT_THAT(report, HasSubstr("| pf | 100 %"));
  EXPECT_THAT(report, HasSubstr("| RRTConnect | 100 %"));
  EXPECT_THAT(report, HasSubstr("| KPIECE1 | 100 %"));
  EXPECT_THAT(report, HasSubstr("| KPIECE-bad | not run: line 30: planner KPIECE1 has no "
                                "parameter 'no_such_parameter'"));
  EXPECT_THAT(report, HasSubstr("| lbtrrt | not run: mamp's registry leaves LBTRRT out"));
  EXPECT_THAT(report, HasSubstr("| foo | not run: OMPL.app's benchmark program knows no planner"));
  EXPECT_THAT(report, HasSubstr("| foo | not run | | | |"));  // in the summary too
  EXPECT_THAT(report, HasSubstr("memory limit 1000 MB"));
  EXPECT_THAT(report, HasSubstr("no objective: each planner's default"));
  EXPECT_THAT(report, HasSubstr("KPIECE1 | no | border_fraction=0.9, "));
  EXPECT_THAT(report, HasSubstr("range=0.5"));  // the cfg's kpiece.range
}

TEST(CliBenchOmplApp, RunsTheCfgsBenchmarkWithPfAdded) {
  const std::string out = test::temporaryDirectory() + "/bench";
  const auto r = runMamp("bench " + quoted(omplappData("offset_robot_bench.cfg")) + " -o " +
                         quoted(out) + " -q");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectBenchOutputs(out, 2, 1.0);
  // Planner Arena's database holds the runs of the planners that ran, and the plots are drawn.
  const auto db = fs::path(out) / "benchmark.db";
  const std::string script = test::writeFile(
      test::temporaryDirectory(), "db.py",
      "import sqlite3\ndb = sqlite3.connect('" + db.string() +
          "')\nprint(db.execute('select count(*) from runs').fetchone()[0],\n"
          "      sorted(r[0] for r in db.execute('select distinct name from plannerConfigs')))\n");
  FILE* pipe = popen(("python3 " + script + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[512] = {};
  const std::string counts = fgets(line, sizeof line, pipe) ? line : "";
  pclose(pipe);
  EXPECT_THAT(counts, HasSubstr("6 ['geometric_KPIECE1', 'geometric_RRTConnect', 'geometric_pf']"))
      << counts;
  bool plot = false;
  for (const auto& entry : fs::directory_iterator(out)) plot |= entry.path().extension() == ".png";
  EXPECT_TRUE(plot);
}

TEST(CliBenchOmplApp, RunsAndTimeLimitOverrideTheCfg) {
  const std::string out = test::temporaryDirectory() + "/bench";
  const auto r = runMamp("bench " + quoted(omplappData("offset_robot_bench.cfg")) + " -o " +
                         quoted(out) + " -q --no-plots --runs 1 --time-limit 0.5");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectBenchOutputs(out, 1, 0.5);
}

TEST(CliBenchOmplApp, ObjectivesAndBadCfgs) {
  const std::string dir = test::temporaryDirectory();
  for (const char* mesh : {"offset_robot.obj", "hole_world.obj"})
    fs::copy_file(omplappData(mesh), dir + "/" + mesh);
  std::string cfg = readText(omplappData("offset_robot_bench.cfg"));
  const std::string header = "[problem]\n";
  const auto variant = [&](const std::string& name, const std::string& problemKeys,
                           const std::string& planners) {
    std::string text = cfg.substr(0, cfg.find("[planner]"));
    text.insert(text.find(header) + header.size(), problemKeys);
    return test::writeFile(dir, name, text + "[planner]\n" + planners);
  };
  const std::string out = test::temporaryDirectory() + "/bench";
  auto r = runMamp("bench " +
                   quoted(variant("length.cfg", "objective = length\nobjective.threshold = 50\n",
                                  "rrtconnect=\n")) +
                   " -o " + quoted(out) + " -q --no-plots");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(readText(fs::path(out) / "report.md"),
              HasSubstr("runs end at: objective length, cost threshold 50"));

  r = runMamp("bench " +
              quoted(variant("clearance.cfg", "objective = max_min_clearance\n", "rrt=\n")) +
              " -o " + quoted(out) + " -q");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("clearance.cfg:5:1: error: objective max_min_clearance"));

  std::string noRuns = cfg;
  noRuns.erase(noRuns.find("run_count=2\n"), 12);
  const std::string noRunsCfg = test::writeFile(dir, "noruns.cfg", noRuns);
  r = runMamp("bench " + quoted(noRunsCfg) + " -o " + quoted(out) + " -q");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("noruns.cfg:19:1: error: no [benchmark] run_count"));
  r = runMamp("bench " + quoted(noRunsCfg) + " -o " + quoted(out) + " -q --no-plots --runs 1");
  EXPECT_EQ(r.exitCode, 0) << r.output;

  r = runMamp("bench " + quoted(omplappData("kinematic_car.cfg")) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("kinodynamic"));
  r = runMamp("bench " + quoted(omplappData("offset_robot_bench.cfg")) + " -o " + quoted(out) +
              " --omplapp " + quoted(dir));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("not for a .cfg"));
}

}  // namespace
}  // namespace mamp
