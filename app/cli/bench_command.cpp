// `mamp bench SUITE.yaml -o DIR`: runs a benchmark suite (benchmarks/suites/) and writes OMPL .log
// files, a Planner Arena database, JSON/CSV data, a markdown report and plots into DIR.
// `mamp bench PROBLEM.cfg -o DIR` runs an OMPL.app problem's own benchmark (cli/omplapp_bench.h).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <set>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/omplapp_bench.h"
#include "cli/option_checks.h"
#include "cli/planning_options.h"
#include "import/omplapp_import.h"
#include "mamp/bench/report.h"
#include "mamp/bench/suite_runner.h"
#include "mamp/core/input_error.h"
#include "mamp/core/utf8_text.h"

namespace mamp::cli {

namespace {

namespace fs = std::filesystem;

/// The OMPL.app problems a suite names, imported from `dir` (none when `dir` is empty). The
/// converted scenes are written under `output`/omplapp: their licence keeps them out of the
/// repository, and there they can be inspected.
std::vector<bench::BenchQuery> omplappQueries(const bench::Suite& suite, const std::string& dir,
                                              const std::string& output) {
  std::vector<bench::BenchQuery> queries;
  if (dir.empty()) return queries;
  fs::create_directories(fs::path(output) / "omplapp");
  for (const auto& problem : suite.omplapp) {
    const fs::path cfg = fs::path(dir) / problem;
    if (!fs::exists(cfg)) throw InputError("--omplapp", 0, 0, "no problem " + cfg.string());
    const fs::path scene = fs::path(output) / "omplapp" / (cfg.stem().string() + ".yaml");
    const import::ImportResult imported = import::importOmplApp(cfg.string(), scene.string());
    queries.push_back(bench::objectQuery(imported.scene, "omplapp " + imported.scene.name));
  }
  return queries;
}

class BenchCommand : public Command {
 public:
  std::string name() const override { return "bench"; }
  std::string summary() const override {
    return "Run a benchmark suite and write logs, a database, a report and plots";
  }
  void configure(CLI::App& app) override {
    app.add_option("suite", suitePath_,
                   "Suite file (benchmarks/suites/*.yaml), or an OMPL.app problem (.cfg): its "
                   "[benchmark] settings and [planner] list, with pf added")
        ->required();
    app.add_option("-o,--output", output_, "Output folder (created)")->required();
    app.add_option("--omplapp", omplapp_,
                   "Folder of OMPL.app problems (.cfg with their meshes) to include");
    app.add_option("--shard", shard_,
                   "Run only part k of N of the suite (k/N, 1-based), for a cluster job array");
    app.add_option("--runs", runs_, "Runs per planner and query (overrides the suite)")
        ->check(CLI::Range(1, 100000));
    app.add_option("--time-limit", timeLimit_, "Seconds per run (overrides the suite)")
        ->check(positiveFiniteNumber());
    app.add_flag("--merge", merge_,
                 "Only merge the shards' results already in the output folder into one report");
    app.add_flag("--no-plots", noPlots_, "Do not draw PNG plots");
    app.add_flag("-q,--quiet", quiet_, "No progress bar");
    plugins_.addTo(app);
  }

  int run() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    plugins_.load();  // before the suite, whose planners may be theirs
    std::optional<CfgBenchmark> cfg;
    if (fs::path(suitePath_).extension() == ".cfg") {
      if (!omplapp_.empty())
        throw InputError("--omplapp", 0, 0, "names OMPL.app problems for a suite, not for a .cfg");
      // Checking the cfg's planners constructs some: seed OMPL first, as for a suite.
      ompl::RNG::setSeed(bench::Suite{}.seed);
      cfg = prepareCfgBenchmark(suitePath_, output_, runs_.has_value(), timeLimit_.has_value());
      for (const auto& warning : cfg->warnings) std::cerr << warning << "\n";
    }
    const bench::Suite suite = cfg ? cfg->suite : bench::loadSuite(suitePath_);
    // Before any planner exists, or the seed would not make runs repeat.
    if (!cfg) ompl::RNG::setSeed(suite.seed);
    bench::RunOptions options;
    options.outputDir = output_;
    options.omplappDir = omplapp_;
    options.runs = runs_;
    options.timeLimit = timeLimit_;
    options.progress = !quiet_;
    options.extraQueries = [this, &cfg](const bench::Suite& s, const std::string& dir) {
      return cfg ? cfg->queries : omplappQueries(s, dir, output_);
    };
    if (shard_) std::tie(options.shardIndex, options.shardCount) = bench::parseShard(*shard_);
    if (merge_ && shard_) throw InputError("--merge", 0, 0, "merges every shard: drop --shard");
    std::error_code error;
    fs::create_directories(output_, error);
    if (error || !fs::is_directory(output_))
      throw InputError("--output", 0, 0,
                       "'" + output_ + "': cannot create the folder" +
                           (error ? " (" + error.message() + ")" : ""));
    const std::string suffix = options.shardCount > 1
                                   ? "-" + std::to_string(options.shardIndex + 1) + "-of-" +
                                         std::to_string(options.shardCount)
                                   : "";

    if (suite.kind == bench::Suite::Kind::Pipeline) {
      nlohmann::json records =
          merge_ ? nlohmann::json::array() : bench::runPipelineSuite(suite, options);
      if (!merge_) writeJson(fs::path(output_) / ("pipeline-part" + suffix + ".json"), records);
      if (merge_) records = mergeParts(output_, "pipeline-part");
      std::cout << bench::writePipelineReport(suite.name, records, output_);
    } else {
      bench::SuiteResults results;
      if (!merge_) {
        results = bench::runOmplSuite(suite, options);
        writeJson(fs::path(output_) / ("results-part" + suffix + ".json"), bench::toJson(results));
      }
      if (options.shardCount == 1 || merge_) {
        if (merge_) results = mergeOmplParts(output_, suite.name);
        std::cout << bench::writeOmplReport(results, output_);
        if (bench::buildPlannerArenaDatabase(output_))
          std::cout << "\nPlanner Arena database: " << (fs::path(output_) / "benchmark.db").string()
                    << "\n";
      } else {
        std::cout << "shard " << *shard_ << " done: " << results.queries.size()
                  << " queries; merge with `mamp bench " << suitePath_ << " -o " << output_
                  << " --merge`\n";
        return kSuccess;
      }
    }
    if (!noPlots_) bench::drawPlots(output_, plotScript());
    std::cout << "\nwrote " << output_ << "\n";
    return kSuccess;
  }

 private:
  static void writeJson(const fs::path& path, const nlohmann::json& json) {
    std::ofstream(path) << json.dump(1);
  }

  static nlohmann::json readJson(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    requireUtf8(text, path.string());
    try {
      return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path.string(), 0, 0,
                       std::string("not a benchmark result file: ") + e.what());
    }
  }

  // The shards' files, PREFIX-k-of-N.json, in k order; all N of one sharding or an error
  // (a missing shard would silently shrink the report, a stale one double it).
  std::vector<fs::path> parts(const std::string& dir, const std::string& prefix) const {
    const std::regex name(prefix + "-([0-9]+)-of-([0-9]+)\\.json");
    std::map<int, fs::path> byShard;
    std::set<int> counts;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::smatch match;
      const std::string file = entry.path().filename().string();
      if (!std::regex_match(file, match, name)) continue;
      byShard[std::stoi(match[1])] = entry.path();
      counts.insert(std::stoi(match[2]));
    }
    const std::string where = "--merge in " + dir;
    if (byShard.empty())
      throw InputError(where, 0, 0,
                       "no " + prefix +
                           "-k-of-N.json shard results; run the shards first (--shard "
                           "k/N with this -o)");
    if (counts.size() > 1)
      throw InputError(
          where, 0, 0,
          "shard results of different shardings (N = " + std::to_string(*counts.begin()) + " and " +
              std::to_string(*counts.rbegin()) + "); keep one sharding per folder");
    const int count = *counts.begin();
    std::string missing;
    for (int k = 1; k <= count; ++k)
      if (!byShard.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    if (!missing.empty())
      throw InputError(where, 0, 0,
                       "shards " + missing + " of " + std::to_string(count) +
                           " have no results yet; run them (--shard k/" + std::to_string(count) +
                           ") before merging");
    std::vector<fs::path> found;
    for (const auto& [k, path] : byShard) found.push_back(path);
    return found;
  }

  nlohmann::json mergeParts(const std::string& dir, const std::string& prefix) const {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& path : parts(dir, prefix))
      for (const auto& record : readJson(path)) all.push_back(record);
    return all;
  }

  bench::SuiteResults mergeOmplParts(const std::string& dir, const std::string& suiteName) const {
    bench::SuiteResults merged;
    bool first = true;
    for (const auto& path : parts(dir, "results-part")) {
      bench::SuiteResults part = bench::suiteResultsFromJson(readJson(path));
      if (part.suite != suiteName)
        throw InputError(path.string(), 0, 0,
                         "results of suite '" + part.suite + "', not of '" + suiteName + "'");
      if (first) merged = part, merged.queries.clear(), merged.shard.clear();
      first = false;
      for (auto& q : part.queries) merged.queries.push_back(std::move(q));
    }
    return merged;
  }

  static std::string plotScript() {
    // Next to the sources (MAMP_SOURCE_DIR) for a build tree; the user may also run it by hand.
    return std::string(MAMP_SOURCE_DIR) + "/benchmarks/plot_results.py";
  }

  PluginOptions plugins_;
  std::string suitePath_;
  std::string output_;
  std::string omplapp_;
  std::optional<std::string> shard_;
  std::optional<int> runs_;
  std::optional<double> timeLimit_;
  bool merge_ = false;
  bool noPlots_ = false;
  bool quiet_ = false;
};

}  // namespace

std::unique_ptr<Command> makeBenchCommand() {
  return std::make_unique<BenchCommand>();
}

}  // namespace mamp::cli
