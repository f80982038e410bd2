// Running suites. OMPL suites go through ompl::tools::Benchmark, one shared SpaceInformation per
// query and every planner on it, and write OMPL .log files that ompl_benchmark_statistics turns
// into a Planner Arena database. The pipeline suite runs the whole manipulation planner.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mamp/bench/bench_query.h"
#include "mamp/bench/results.h"
#include "mamp/bench/suite.h"

namespace mamp::bench {

struct RunOptions {
  std::string outputDir;
  std::string omplappDir;  // folder of OMPL.app problems; empty: none
  int shardIndex = 0;  // 0-based: this run does the work items i with i % shardCount == shardIndex
  int shardCount = 1;
  std::optional<int> runs;  // overrides the suite's
  std::optional<double> timeLimit;
  bool progress = true;  // a progress bar on stderr
  /// Adds queries the benchmarks layer cannot build itself (OMPL.app problems, via the importer).
  std::function<std::vector<BenchQuery>(const Suite&, const std::string& omplappDir)> extraQueries;
};

SuiteResults runOmplSuite(const Suite& suite, const RunOptions& options);

/// Runs the pipeline suite: for every scene, configuration and run, plans and validates; returns
/// one JSON record per run (written by the caller as JSON and CSV).
nlohmann::json runPipelineSuite(const Suite& suite, const RunOptions& options);

/// Parses "k/N" (1-based k) into 0-based index and count; InputError when malformed.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace mamp::bench
