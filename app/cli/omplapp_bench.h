// `mamp bench PROBLEM.cfg`: OMPL.app's own benchmark definition (the cfg's [benchmark] time
// limit, memory limit and run count, its [planner] list, its objective) run on the imported
// problem, with PotentialField beside the planners the cfg names (docs/benchmarks.md).
#pragma once

#include <string>
#include <vector>

#include "mamp/bench/bench_query.h"
#include "mamp/bench/suite.h"

namespace mamp::cli {

struct CfgBenchmark {
  bench::Suite suite;
  std::vector<bench::BenchQuery> queries;  // the imported problem
  std::vector<std::string> warnings;       // "file:line: warning: ..."
};

/// Imports the problem into `outputDir`/omplapp/<stem>.yaml and builds the suite. A missing
/// run_count or time_limit is an InputError unless `runsGiven` or `timeLimitGiven` (--runs,
/// --time-limit) replace it.
CfgBenchmark prepareCfgBenchmark(const std::string& cfgFile, const std::string& outputDir,
                                 bool runsGiven, bool timeLimitGiven);

}  // namespace mamp::cli
