#include "cli/omplapp_bench.h"

#include <filesystem>

#include "import/omplapp_import.h"
#include "import/omplapp_planners.h"
#include "mamp/core/input_error.h"

namespace mamp::cli {

namespace {

namespace fs = std::filesystem;

std::string warningText(const std::string& file, const import::ImportWarning& w) {
  return file + (w.line > 0 ? ":" + std::to_string(w.line) : "") + ": warning: " + w.text;
}

/// The [benchmark] settings; a missing one OMPL.app needs is an error unless an option gives it.
void applyBenchmarkSettings(const import::OmplAppProblem& p, bool runsGiven, bool timeLimitGiven,
                            CfgBenchmark& out) {
  const auto missing = [&](const std::string& key, const std::string& option) {
    return InputError(p.cfgFile, p.benchmarkLine, p.benchmarkLine > 0 ? 1 : 0,
                      "no [benchmark] " + key +
                          " (OMPL.app needs time_limit, mem_limit and run_count to run a "
                          "benchmark); give it, or " +
                          option);
  };
  if (p.runCount)
    out.suite.runs = *p.runCount;
  else if (!runsGiven)
    throw missing("run_count", "--runs");
  if (p.timeLimit)
    out.suite.timeLimit = *p.timeLimit;
  else if (!timeLimitGiven)
    throw missing("time_limit", "--time-limit");
  if (p.memoryLimit)
    out.suite.memoryLimit = *p.memoryLimit;
  else
    out.warnings.push_back(warningText(
        p.cfgFile, {p.benchmarkLine, "no [benchmark] mem_limit: OMPL's default, 4096 MB"}));
}

void applyObjective(const import::OmplAppProblem& p, bench::Suite& suite) {
  if (p.objective == "max_min_clearance")
    throw InputError(p.cfgFile, p.objectiveLine, 1,
                     "objective max_min_clearance maximises the clearance the validity checker "
                     "reports, and mamp's checkers report none; use length or mechanical_work");
  // As OMPL.app: the cfg's objective, or none at all (each planner's default).
  suite.firstSolution = false;
  suite.objective = p.objective;
  suite.objectiveThreshold = p.objectiveThreshold;
}

}  // namespace

CfgBenchmark prepareCfgBenchmark(const std::string& cfgFile, const std::string& outputDir,
                                 bool runsGiven, bool timeLimitGiven) {
  CfgBenchmark out;
  const fs::path sceneDir = fs::path(outputDir) / "omplapp";
  std::error_code ec;
  fs::create_directories(sceneDir, ec);
  const fs::path scene = sceneDir / (fs::path(cfgFile).stem().string() + ".yaml");
  const import::ImportResult imported = import::importOmplApp(cfgFile, scene.string());
  const import::OmplAppProblem& p = imported.problem;
  for (const auto& w : imported.warnings) out.warnings.push_back(warningText(cfgFile, w));

  out.suite.name = p.name;
  out.suite.file = cfgFile;
  out.suite.kind = bench::Suite::Kind::Ompl;
  applyBenchmarkSettings(p, runsGiven, timeLimitGiven, out);
  applyObjective(p, out.suite);
  for (auto& planner : import::mapOmplAppPlanners(p))
    out.suite.planners.push_back({planner.label, planner.spec, planner.notRun});
  if (out.suite.planners.size() == 1)
    out.warnings.push_back(
        warningText(cfgFile, {0, "no [planner] list: only pf runs (OMPL.app would run nothing)"}));

  bench::BenchQuery query = bench::objectQuery(imported.scene, "omplapp " + imported.scene.name);
  query.goalThreshold = p.goalThreshold;
  out.queries.push_back(std::move(query));
  return out;
}

}  // namespace mamp::cli
