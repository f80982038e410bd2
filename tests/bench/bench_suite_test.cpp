// The benchmark suites: loading, query building, and `mamp bench` end to end (OMPL logs, the
// Planner Arena database built by ompl_benchmark_statistics, reports, shards).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mamp/bench/bench_query.h"
#include "mamp/bench/random_world.h"
#include "mamp/bench/suite.h"
#include "mamp/bench/suite_runner.h"
#include "mamp/core/exact_geometry.h"
#include "mamp/core/input_error.h"
#include "support/test_paths.h"

namespace mamp::bench {
namespace {

namespace fs = std::filesystem;

std::string writeSuite(const std::string& text) {
  const std::string path = test::temporaryDirectory() + "/suite.yaml";
  std::ofstream(path) << text;
  return path;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// Runs a Python snippet with Debian's interpreter and returns its output (sqlite3 checks).
std::string python(const std::string& code) {
  const std::string script = test::temporaryDirectory() + "/check.py";
  std::ofstream(script) << code;
  const std::string command =
      std::string(fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3") + " " + script +
      " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

TEST(BenchSuite, LoadsTheShippedSuites) {
  for (const char* name :
       {"object_queries", "arm_queries", "infeasible_queries", "pipeline", "scaling"}) {
    const Suite suite =
        loadSuite(test::sourcePath(std::string("benchmarks/suites/") + name + ".yaml"));
    EXPECT_EQ(suite.name, name);
    if (suite.kind == Suite::Kind::Ompl) {
      EXPECT_FALSE(suite.planners.empty());
      EXPECT_EQ(suite.planners.front().spec.type, "pf");
      // Every listed query builds, with a valid start and goal, on its own SpaceInformation.
      for (const auto& q : suite.queries) {
        const BenchQuery built = buildQuery(suite, q);
        EXPECT_TRUE(built.si->isValid(built.start->get())) << built.label;
        EXPECT_TRUE(built.si->isValid(built.goal->get())) << built.label;
      }
    } else {
      EXPECT_FALSE(suite.setups.empty());
    }
  }
}

TEST(BenchSuite, RejectsBadSuitesAtTheirPlace) {
  const auto expectError = [](const std::string& text, int line, const std::string& words) {
    try {
      loadSuite(writeSuite(text));
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError("name: x\nkind: ompl\nplanners: [pf]\nqueris: []\n", 4, "did you mean 'queries'");
  expectError("name: x\nkind: grid\n", 2, "ompl or pipeline");
  expectError(
      "name: x\nkind: ompl\nplanners: [pf]\nruns: 0\nqueries: [{scene: a.yaml, object: B}]\n", 4,
      "runs");
  expectError("name: x\nkind: ompl\nplanners: [pf]\n", 1, "no queries");
  expectError("name: x\nkind: ompl\nsearch_time_limit: 5\nplanners: [pf]\n", 3,
              "bounds a pipeline run");
  expectError("name: x\nkind: ompl\nplanners: [pf]\nqueries: [{scene: a.yaml}]\n", 4,
              "needs 'object'");
}

TEST(BenchSuite, UnknownPlannersAndParametersAreReportedWhenUsed) {
  const Suite suite = loadSuite(
      writeSuite("name: x\nkind: ompl\nplanners: [RRTConect]\nqueries: [{scene: a, object: B}]\n"));
  EXPECT_EQ(suite.planners.front().spec.type, "RRTConect");  // checked by the runner, with the list
}

TEST(BenchSuite, ParsesShards) {
  EXPECT_EQ(parseShard("1/1"), std::make_pair(0, 1));
  EXPECT_EQ(parseShard("3/8"), std::make_pair(2, 8));
  EXPECT_THROW(parseShard("0/4"), InputError);
  EXPECT_THROW(parseShard("5/4"), InputError);
  EXPECT_THROW(parseShard("2"), InputError);
  EXPECT_THROW(parseShard("a/b"), InputError);
}

TEST(BenchSuite, RandomWorldsRepeatForASeedAndKeepStartAndGoalFree) {
  const Scene a = randomWorld(5, 12), b = randomWorld(5, 12), c = randomWorld(6, 12);
  ASSERT_EQ(a.obstacles.size(), 12u);
  EXPECT_EQ(a.obstacles.front().polygon.vertices, b.obstacles.front().polygon.vertices);
  EXPECT_NE(a.obstacles.front().polygon.vertices, c.obstacles.front().polygon.vertices);
  const BenchQuery q = objectQuery(a, "random");
  EXPECT_TRUE(q.si->isValid(q.start->get()));
  EXPECT_TRUE(q.si->isValid(q.goal->get()));
}

TEST(BenchCommand, WritesLogsADatabaseAndAReport) {
  const std::string out = test::temporaryDirectory() + "/tiny";
  const auto result =
      test::runMamp("bench " + test::sourcePath("tests/data/bench/tiny_suite.yaml") + " -o " + out +
                    " -q --no-plots");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  // One OMPL log per query, and the database ompl_benchmark_statistics made from them.
  int logs = 0;
  for (const auto& entry : fs::directory_iterator(out)) logs += entry.path().extension() == ".log";
  EXPECT_EQ(logs, 2);
  ASSERT_TRUE(fs::exists(fs::path(out) / "benchmark.db")) << result.output;
  const std::string counts = python(
      "import sqlite3\n"
      "db = sqlite3.connect('" +
      out +
      "/benchmark.db')\n"
      "print(db.execute('select count(*) from experiments').fetchone()[0])\n"
      "print(db.execute('select count(*) from runs').fetchone()[0])\n"
      "print(sorted(r[0] for r in db.execute('select distinct name from plannerConfigs')))\n"
      "cols = [c[1] for c in db.execute('pragma table_info(runs)')]\n"
      "print('expanded_cells' in cols, 'nf1_time' in cols, 'proved_infeasible' in cols, "
      "'solve_time' in cols)\n");
  std::istringstream lines(counts);
  std::string experiments, runs, planners, columns;
  std::getline(lines, experiments);
  std::getline(lines, runs);
  std::getline(lines, planners);
  std::getline(lines, columns);
  EXPECT_EQ(experiments, "2") << counts;
  EXPECT_EQ(runs, "8") << counts;  // 2 queries x 2 planners x 2 runs
  EXPECT_NE(planners.find("pf"), std::string::npos) << counts;
  EXPECT_NE(planners.find("rrtc"), std::string::npos) << counts;
  EXPECT_EQ(columns, "True True True True")
      << counts;  // PF's own run properties reach the database

  const auto json = readJson(fs::path(out) / "results.json");
  ASSERT_EQ(json["queries"].size(), 2u);
  for (const auto& q : json["queries"]) {
    ASSERT_EQ(q["planners"].size(), 2u);
    for (const auto& p : q["planners"]) {
      ASSERT_EQ(p["runs"].size(), 2u);
      for (const auto& r : p["runs"]) {
        EXPECT_TRUE(r["solved"].get<bool>()) << q["label"] << " " << p["label"];
        // The time is the solve itself: positive, and inside OMPL's window around it (OMPL
        // reads the system clock, SolveTimer the steady one: a millisecond of slack).
        EXPECT_GT(r["seconds"].get<double>(), 0.0);
        EXPECT_LE(r["seconds"].get<double>(), r["ompl_seconds"].get<double>() + 1e-3);
      }
    }
  }
  // OBJ_3's query cannot go straight: PotentialField searches, and its expanded cells are recorded.
  EXPECT_GT(json["queries"][0]["planners"][0]["runs"][0]["graph"].get<double>(), 0.0);
  std::ifstream report(fs::path(out) / "report.md");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("| pf | 100 %"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("## Planners"), std::string::npos);
  EXPECT_NE(text.str().find("range="),
            std::string::npos);  // RRTConnect's parameters, SelfConfig's range
}

// Every run starts cold unless the suite asks for warm runs; then pf reuses the C-space layers of
// the runs before, and the report says so.
TEST(BenchCommand, OnlyWarmSuitesReuseTheCSpaceAcrossRuns) {
  for (const bool warm : {false, true}) {
    const std::string suite =
        writeSuite("name: warmth\nkind: ompl\nruns: 3\ntime_limit: 2.0\nseed: 1\nplanners: [pf]\n" +
                   std::string(warm ? "warm: true\n" : "") +
                   "queries:\n  - {scene: " + test::sourcePath("scenes/koga1992.yaml") +
                   ", object: OBJ_1, at_goal: [OBJ_2]}\n");
    const std::string out = test::temporaryDirectory() + (warm ? "/warm" : "/cold");
    const auto result = test::runMamp("bench " + suite + " -o " + out + " -q --no-plots");
    ASSERT_EQ(result.exitCode, 0) << result.output;
    const std::string reused = python(
        "import sqlite3\n"
        "db = sqlite3.connect('" +
        out +
        "/benchmark.db')\n"
        "r = db.execute('select sum(cspace_layers_reused), sum(cspace_layers_built), count(*) "
        "from runs').fetchone()\n"
        "print(r[0] > 0, r[1], r[2])\n");
    // The proof of this infeasible step builds the fixed obstacles' layer and one per other
    // object in the first run, at half resolution (pf's first look) and at full; a warm suite
    // builds none after it.
    EXPECT_EQ(reused, warm ? "True 6 3\n" : "False 18 3\n") << reused;
    std::ifstream report(fs::path(out) / "report.md");
    std::stringstream text;
    text << report.rdbuf();
    EXPECT_EQ(text.str().find("WARM RUNS") != std::string::npos, warm) << text.str();
  }
}

TEST(BenchCommand, ShardsSplitTheWorkAndMergeIntoOneReport) {
  const std::string out = test::temporaryDirectory() + "/sharded";
  const std::string suite = test::sourcePath("tests/data/bench/tiny_suite.yaml");
  for (const char* shard : {"1/2", "2/2"}) {
    const auto part =
        test::runMamp("bench " + suite + " -o " + out + " -q --no-plots --runs 1 --shard " + shard);
    ASSERT_EQ(part.exitCode, 0) << part.output;
  }
  const auto first = readJson(fs::path(out) / "results-part-1-of-2.json");
  const auto second = readJson(fs::path(out) / "results-part-2-of-2.json");
  ASSERT_EQ(first["queries"].size(), 1u);
  ASSERT_EQ(second["queries"].size(), 1u);
  EXPECT_NE(first["queries"][0]["label"], second["queries"][0]["label"]);
  const auto merged = test::runMamp("bench " + suite + " -o " + out + " -q --no-plots --merge");
  ASSERT_EQ(merged.exitCode, 0) << merged.output;
  EXPECT_EQ(readJson(fs::path(out) / "results.json")["queries"].size(), 2u);
  EXPECT_TRUE(fs::exists(fs::path(out) / "benchmark.db"));
  EXPECT_EQ(test::runMamp("bench " + suite + " -o " + out + " --shard 3/2").exitCode, 2);
  EXPECT_EQ(test::runMamp("bench " + suite + " -o " + out + " --shard ''").exitCode, 2);
}

TEST(BenchCommand, MergingRefusesMissingOrMixedShards) {
  const std::string out = test::temporaryDirectory() + "/partial";
  const std::string suite = test::sourcePath("tests/data/bench/tiny_suite.yaml");
  const auto run = [&](const std::string& options) {
    return test::runMamp("bench " + suite + " -o " + out + " -q --no-plots --runs 1 " + options);
  };
  auto r = run("--merge");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("no results-part-k-of-N.json"), std::string::npos) << r.output;
  ASSERT_EQ(run("--shard 1/3").exitCode, 0);
  r = run("--merge");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("shards 2, 3 of 3 have no results yet"), std::string::npos) << r.output;
  ASSERT_EQ(run("--shard 1/2").exitCode, 0);
  r = run("--merge");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("different shardings"), std::string::npos) << r.output;
  EXPECT_EQ(run("--merge --shard 1/2").exitCode, 2);
}

TEST(BenchCommand, AnOutputFolderThatCannotBeCreatedExitsTwo) {
  const std::string file = test::temporaryDirectory() + "/a-file";
  std::ofstream(file) << "not a folder";
  const auto r = test::runMamp("bench " + test::sourcePath("tests/data/bench/tiny_suite.yaml") +
                               " -o " + file + "/results -q");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create the folder"), std::string::npos) << r.output;
}

TEST(BenchCommand, PipelineSuiteWritesJsonAndCsvOfValidatedPlans) {
  const std::string out = test::temporaryDirectory() + "/pipeline";
  const auto result =
      test::runMamp("bench " + test::sourcePath("tests/data/bench/tiny_pipeline.yaml") + " -o " +
                    out + " -q --no-plots");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto records = readJson(fs::path(out) / "pipeline.json");
  ASSERT_EQ(records.size(), 4u);  // 2 scenes x 1 configuration x 2 runs
  for (const auto& r : records) {
    EXPECT_TRUE(r["success"].get<bool>()) << r.dump();
    EXPECT_TRUE(r["valid"].get<bool>());
    EXPECT_LE(r["makespan"].get<double>(), r["sequential_makespan"].get<double>());
    EXPECT_GE(r["object_queries"].get<int>(), 1);
  }
  std::ifstream csv(fs::path(out) / "pipeline.csv");
  std::string header, line;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_NE(header.find("seconds_arm_planning"), std::string::npos);
}

TEST(BenchCommand, APipelineRunStoppedBySearchTimeLimitIsNoPlanFound) {
  // Without the limit this scene proves that no plan exists; stopped at once, it proves nothing.
  const std::string suite =
      writeSuite("name: stop\nkind: pipeline\nruns: 1\nsearch_time_limit: 1e-9\nscenes: [" +
                 test::sourcePath("tests/data/scenes/sealed_goal_among_others.yaml") +
                 "]\nconfigs: [{label: pf, file: " + test::sourcePath("configs/pf.yaml") + "}]\n");
  const std::string out = test::temporaryDirectory() + "/stop";
  const auto result = test::runMamp("bench " + suite + " -o " + out + " -q --no-plots");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto records = readJson(fs::path(out) / "pipeline.json");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["outcome"], "no plan found") << records[0].dump();
  EXPECT_EQ(records[0]["failure"], "search_time_limit reached") << records[0].dump();
  EXPECT_TRUE(records[0].value("search_stopped", false)) << records[0].dump();
  EXPECT_FALSE(records[0]["success"].get<bool>());
}

TEST(BenchCommand, ScalingSuiteReportsQueriesAgainstTheBoundAndTheRatio) {
  const std::string out = test::temporaryDirectory() + "/scaling";
  const auto result =
      test::runMamp("bench " + test::sourcePath("tests/data/bench/tiny_scaling.yaml") + " -o " +
                    out + " -q --no-plots");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto records = readJson(fs::path(out) / "pipeline.json");
  ASSERT_EQ(records.size(), 2u);  // objects 2 and 3, 2 arms, 1 scene each, 1 configuration
  std::set<int> objects;
  for (const auto& r : records) {
    objects.insert(r["objects"].get<int>());
    EXPECT_EQ(r["arms"].get<int>(), 2);
    const int n = r["objects"].get<int>();
    EXPECT_DOUBLE_EQ(r["object_query_bound"].get<double>(), n * std::ldexp(1.0, n - 1));
    EXPECT_NE(r["generator"].get<std::string>().find("mamp generate --seed"), std::string::npos);
    if (r["success"].get<bool>()) {
      EXPECT_LE(r["object_queries"].get<double>(), r["object_query_bound"].get<double>());
      EXPECT_LE(r["makespan"].get<double>(), r["sequential_makespan"].get<double>());
    }
  }
  EXPECT_EQ(objects, (std::set<int>{2, 3}));
  const std::string report = readText(fs::path(out) / "report.md");
  EXPECT_NE(report.find("## Scaling: generated scenes"), std::string::npos) << report;
  EXPECT_NE(report.find("| n 2^(n-1) |"), std::string::npos);
  EXPECT_NE(report.find("| planned | stopped |"), std::string::npos);
  EXPECT_NE(report.find("Median ratio of parallel to sequential makespan"), std::string::npos);
}

TEST(BenchSuite, GeneratedScenesAreCheckedAtTheirPlace) {
  const auto expectError = [](const std::string& text, int line, const std::string& words) {
    try {
      loadSuite(writeSuite(text));
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError("name: x\nkind: pipeline\nconfigs: []\n", 1, "needs 'scenes' (files) or 'generated'");
  expectError("name: x\nkind: pipeline\ngenerated: {objects: [2, 41], arms: [2]}\nconfigs: []\n", 3,
              "objects element 1");
  expectError("name: x\nkind: pipeline\ngenerated: {objects: [2], arms: []}\nconfigs: []\n", 3,
              "at least one");
  expectError("name: x\nkind: pipeline\ngenerated: {objects: [2], arms: [2], sizes: 3}\n", 3,
              "unknown key 'sizes'");
}

}  // namespace
}  // namespace mamp::bench
