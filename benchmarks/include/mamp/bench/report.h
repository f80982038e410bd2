// Reports of a benchmark run: a markdown report (per query and planner: success, median and p90
// time, median raw and simplified path length, graph states or expanded cells; per suite the
// ratios against the potential-field planner), the JSON and CSV data, and PNG plots drawn by
// benchmarks/plot_results.py (matplotlib).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mamp/bench/results.h"

namespace mamp::bench {

/// Writes report.md and results.json into `dir`; returns the report's text.
std::string writeOmplReport(const SuiteResults& results, const std::string& dir);

/// Writes report.md, pipeline.json and pipeline.csv into `dir`; returns the report's text.
std::string writePipelineReport(const std::string& suite, const nlohmann::json& records,
                                const std::string& dir);

/// Runs ompl_benchmark_statistics on every .log file in `dir` into `dir`/benchmark.db. Returns
/// false (and says why on stderr) when the tool is missing or fails.
bool buildPlannerArenaDatabase(const std::string& dir);

/// Draws the plots with benchmarks/plot_results.py; false when Python/matplotlib is missing.
bool drawPlots(const std::string& dir, const std::string& scriptPath);

/// Geometric mean of other/pf median times over the queries both solve in at least half their
/// runs (all queries when `timeToAnswer`, for infeasible suites); NaN when there are none.
double speedupOfPotentialField(const SuiteResults& results, const std::string& otherLabel,
                               const std::string& pfLabel, bool timeToAnswer);

}  // namespace mamp::bench
