// What a benchmark run records, per query and planner, in the form the reports and the JSON and
// CSV files use. OMPL's own .log files (for ompl_benchmark_statistics / Planner Arena) are
// written beside them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mamp::bench {

struct RunRecord {
  bool solved = false;
  bool provedInfeasible = false;  // PotentialField proved that no path exists
  double seconds = 0.0;           // the planner's solve() itself (bench/src/solve_timer.h)
  double length = 0.0;            // raw path length, when solved
  double simplifiedLength = 0.0;  // after OMPL's simplification, when solved
  double graph = 0.0;             // planner graph states; PotentialField: expanded cells
  double potentialSeconds = 0.0;  // PotentialField: time building the potential (NF1)
  std::string status;
  /// PotentialField: neither solved nor proved within its time or refinement limit.
  bool notFoundAtResolution = false;
  double cspaceSeconds = 0.0;  // PotentialField: building its certified C-space
  /// OMPL's own "time REAL": solve() plus starting and joining the condition's thread.
  double omplSeconds = 0.0;
};

struct PlannerResults {
  std::string label;
  std::string plannerName;                    // OMPL's name in the log
  std::map<std::string, std::string> params;  // after setup (SelfConfig values included)
  bool anytime = false;
  std::string unsupported;  // why the planner cannot run on this query's space (no runs then)
  std::vector<RunRecord> runs;
};

struct QueryResults {
  std::string label;
  std::string logFile;
  std::vector<PlannerResults> planners;
};

struct SuiteResults {
  std::string suite;
  std::string kind;  // "ompl"
  int runs = 0;
  double timeLimit = 0.0;
  double timeScale = 1.0;    // MAMP_TIME_SCALE in effect: every run had timeLimit x timeScale
  double memoryLimit = 0.0;  // MB per run (OMPL's Benchmark stops a planner past it)
  std::string objective;     // how runs end: first solution, an objective, or the defaults
  bool warm = false;         // PotentialField kept its C-space cache across runs
  unsigned seed = 0;
  std::string shard;  // "k/N", or "" for the whole suite
  std::vector<QueryResults> queries;
};

nlohmann::json toJson(const SuiteResults& results);
SuiteResults suiteResultsFromJson(const nlohmann::json& json);

/// Summary statistics of one planner on one query.
struct PlannerSummary {
  double successRate = 0.0;
  double provedInfeasibleRate = 0.0;
  double notFoundAtResolutionRate = 0.0;
  double medianSeconds = 0.0;
  double p90Seconds = 0.0;
  double medianLength = 0.0;  // over solved runs (NaN if none)
  double medianSimplifiedLength = 0.0;
  double medianGraph = 0.0;
  double medianPotentialSeconds = 0.0;
  double medianCSpaceSeconds = 0.0;
};

PlannerSummary summarize(const PlannerResults& results);

double median(std::vector<double> values);
/// The p-quantile (0..1) by linear interpolation.
double quantile(std::vector<double> values, double p);

}  // namespace mamp::bench
