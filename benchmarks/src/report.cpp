#include "mamp/bench/report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>

#include <ompl/config.h>

namespace mamp::bench {

namespace fs = std::filesystem;

namespace {

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string percent(double rate) {
  return fixed(100.0 * rate, 0) + " %";
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string python() {
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

const PlannerResults* find(const QueryResults& q, const std::string& label) {
  for (const auto& p : q.planners)
    if (p.label == label) return &p;
  return nullptr;
}

}  // namespace

double speedupOfPotentialField(const SuiteResults& results, const std::string& otherLabel,
                               const std::string& pfLabel, bool timeToAnswer) {
  double logSum = 0.0;
  int count = 0;
  for (const auto& q : results.queries) {
    const PlannerResults* pf = find(q, pfLabel);
    const PlannerResults* other = find(q, otherLabel);
    if (!pf || !other || !pf->unsupported.empty() || !other->unsupported.empty()) continue;
    const PlannerSummary a = summarize(*pf), b = summarize(*other);
    if (!timeToAnswer && (a.successRate < 0.5 || b.successRate < 0.5)) continue;
    if (a.medianSeconds <= 0.0 || b.medianSeconds <= 0.0) continue;
    logSum += std::log(b.medianSeconds / a.medianSeconds);
    ++count;
  }
  return count ? std::exp(logSum / count) : std::nan("");
}

std::string writeOmplReport(const SuiteResults& results, const std::string& dir) {
  std::ostringstream md;
  md << "# Benchmark `" << results.suite << "`\n\n"
     << "- runs per planner and query: " << results.runs << "; time limit " << results.timeLimit
     << " s per run"
     << (results.timeScale != 1.0
             ? " (x " + fixed(results.timeScale, 1) + " by MAMP_TIME_SCALE: not comparable)"
             : std::string())
     << (results.memoryLimit > 0 ? "; memory limit " + fixed(results.memoryLimit, 0) + " MB" : "")
     << "; seed " << results.seed << (results.shard.empty() ? "" : "; shard " + results.shard)
     << "\n"
     << "- machine: " << std::thread::hardware_concurrency() << " hardware threads; OMPL "
     << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION << "\n"
     << "- every planner shares one SpaceInformation per query (same state space, validity checker "
        "and "
        "collision step); OMPL planners run at their defaults (SelfConfig picks ranges) unless "
        "listed below\n"
     << "- runs end at: "
     << (results.objective.empty()
             ? "first solution (path length with cost threshold infinity; BIT*'s "
               "stop_on_each_solution_improvement)"
             : results.objective)
     << "\n"
     << "- times are each planner's solve() itself, timed around it (OMPL's own time, in the "
        ".log files and as ompl_seconds in results.json, adds starting and joining the "
        "condition's thread, about 1 ms); they include each planner's own precomputation (PF: its "
        "certified C-space and its potential, built inside the solve); "
     << (results.warm ? "WARM RUNS (the suite's warm: true): PF keeps its C-space cache across "
                        "runs, so every run after a query's first reuses the layers built before; "
                        "its times are not those of a cold start; "
                      : "every run starts cold (the planner's clear() drops PF's C-space cache); ")
     << "'solved' means an exact solution; PotentialField's 'proved "
        "infeasible' means start and goal are disconnected through cells that are not FULL, so no "
        "path exists at any resolution; 'not found at resolution' means PF neither solved nor "
        "proved within its time or refinement limit; sampling planners can only time out\n"
     << "- PRM checks for a solution in a second thread: its runs do not repeat exactly\n\n";

  // Planners and their parameters, from the first query.
  if (!results.queries.empty()) {
    md << "## Planners\n\n| planner | anytime | parameters (after setup) |\n| --- | --- | --- |\n";
    for (const auto& p : results.queries.front().planners) {
      if (!p.unsupported.empty()) continue;
      std::string params;
      for (const auto& [k, v] : p.params) params += (params.empty() ? "" : ", ") + k + "=" + v;
      md << "| " << p.label << " | " << (p.anytime ? "yes" : "no") << " | " << params << " |\n";
    }
    md << "\n";
  }

  md << "## Results per query\n\n";
  for (const auto& q : results.queries) {
    md << "### " << q.label << "\n\n"
       << "| planner | solved | proved infeasible | not found at resolution | median time (ms) | "
          "p90 time (ms) | median length | median simplified length | median graph states / PF "
          "cells | median C-space (ms) | median NF1 (ms) |\n"
       << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto& p : q.planners) {
      if (!p.unsupported.empty()) {
        md << "| " << p.label << " | not run: " << p.unsupported << " | | | | | | | | | |\n";
        continue;
      }
      const PlannerSummary s = summarize(p);
      md << "| " << p.label << " | " << percent(s.successRate) << " | "
         << percent(s.provedInfeasibleRate) << " | " << percent(s.notFoundAtResolutionRate) << " | "
         << fixed(1000 * s.medianSeconds, 2) << " | " << fixed(1000 * s.p90Seconds, 2) << " | "
         << fixed(s.medianLength, 2) << " | " << fixed(s.medianSimplifiedLength, 2) << " | "
         << fixed(s.medianGraph, 0) << " | " << fixed(1000 * s.medianCSpaceSeconds, 2) << " | "
         << fixed(1000 * s.medianPotentialSeconds, 2) << " |\n";
    }
    md << "\n";
  }

  // Per planner over the suite, and PF's ratios.
  if (!results.queries.empty()) {
    std::string pfLabel;
    for (const auto& p : results.queries.front().planners)
      if (p.plannerName.rfind("pf", 0) == 0 || p.label.rfind("pf", 0) == 0)
        pfLabel = pfLabel.empty() ? p.label : pfLabel;
    bool infeasibleSuite = true;
    for (const auto& q : results.queries)
      for (const auto& p : q.planners)
        for (const auto& r : p.runs)
          if (r.solved) infeasibleSuite = false;
    md << "## Summary\n\n| planner | queries solved in every run | mean success | median of median "
          "times (ms) | "
       << (infeasibleSuite ? "time to answer / PF's" : "median time / PF's (both solved)") << " |\n"
       << "| --- | --- | --- | --- | --- |\n";
    for (const auto& first : results.queries.front().planners) {
      int always = 0;
      double successSum = 0.0;
      std::vector<double> medians;
      for (const auto& q : results.queries) {
        const PlannerResults* p = find(q, first.label);
        if (!p || !p->unsupported.empty()) continue;
        const PlannerSummary s = summarize(*p);
        always += s.successRate >= 1.0;
        successSum += s.successRate;
        medians.push_back(s.medianSeconds);
      }
      if (medians.empty()) {  // listed (an OMPL.app cfg's planner mamp cannot run), never run
        md << "| " << first.label << " | not run | | | |\n";
        continue;
      }
      const double ratio =
          pfLabel.empty() ? std::nan("")
                          : speedupOfPotentialField(results, first.label, pfLabel, infeasibleSuite);
      md << "| " << first.label << " | " << always << " of " << results.queries.size() << " | "
         << percent(successSum / std::max<std::size_t>(1, results.queries.size())) << " | "
         << fixed(1000 * median(medians), 2) << " | " << fixed(ratio, 2) << " |\n";
    }
    md << "\nA ratio above 1 means the planner took longer than PotentialField (geometric mean "
          "over the queries"
       << (infeasibleSuite ? ")." : " both solve in at least half their runs).") << "\n";
  }

  const std::string text = md.str();
  writeFile(fs::path(dir) / "report.md", text);
  writeFile(fs::path(dir) / "results.json", toJson(results).dump(1));
  return text;
}

namespace {

/// The generated scenes of a pipeline suite by size: the time per stage, the object queries
/// against the sequencer's bound n 2^(n-1), the makespans and their ratio; then the median ratio
/// per configuration. Nothing when the suite has no generated scenes.
void writeScalingTable(const nlohmann::json& records, std::ostringstream& md) {
  std::map<std::tuple<int, int, std::string>, std::vector<const nlohmann::json*>> groups;
  std::map<std::string, std::vector<double>> ratios;
  for (const auto& r : records) {
    if (!r.contains("objects")) continue;
    groups[{r.at("objects").get<int>(), r.at("arms").get<int>(), r.at("config").get<std::string>()}]
        .push_back(&r);
    if (r.at("success").get<bool>() && r.at("sequential_makespan").get<double>() > 0)
      ratios[r.at("config").get<std::string>()].push_back(
          r.at("makespan").get<double>() / r.at("sequential_makespan").get<double>());
  }
  if (groups.empty()) return;
  md << "\n## Scaling: generated scenes\n\n"
     << "Medians over the scenes (and runs) of each size; times of every run on a generated scene, "
        "a run stopped at search_time_limit counting its measured time, at least the limit "
        "(parallelization: of the runs "
        "with a plan). 'planned' counts valid plans; 'stopped' the runs that reached "
        "search_time_limit; the others found no plan (see pipeline.json for why) or the generator "
        "gave up.\n\n"
     << "| objects | arms | config | planned | stopped | total (s) | sequencing (s) | arm planning "
        "(s) | parallelization (s) | object queries | n 2^(n-1) | makespan (s) | sequential (s) | "
        "ratio |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [key, runs] : groups) {
    std::vector<double> total, seq, arm, par, queries, makespan, sequential, ratio;
    int ok = 0, stopped = 0;
    double bound = 0.0;
    for (const auto* r : runs) {
      bound = r->at("object_query_bound").get<double>();
      if (!r->contains("seconds")) continue;  // the generator gave up
      total.push_back(r->at("seconds").get<double>());
      seq.push_back(r->at("seconds_sequencing").get<double>());
      arm.push_back(r->at("seconds_arm_planning").get<double>());
      queries.push_back(r->at("object_queries").get<double>());
      if (r->value("search_stopped", false)) ++stopped;
      if (!r->at("success").get<bool>()) continue;
      ++ok;
      // Only a run with a plan parallelizes: a run without one would count as 0 s.
      par.push_back(r->at("seconds_parallelization").get<double>());
      makespan.push_back(r->at("makespan").get<double>());
      sequential.push_back(r->at("sequential_makespan").get<double>());
      ratio.push_back(makespan.back() / sequential.back());
    }
    md << "| " << std::get<0>(key) << " | " << std::get<1>(key) << " | " << std::get<2>(key)
       << " | " << ok << "/" << runs.size() << " | " << stopped << " | " << fixed(median(total), 3)
       << " | " << fixed(median(seq), 3) << " | " << fixed(median(arm), 3) << " | "
       << fixed(median(par), 3) << " | " << fixed(median(queries), 0) << " | " << fixed(bound, 0)
       << " | " << fixed(median(makespan), 1) << " | " << fixed(median(sequential), 1) << " | "
       << fixed(median(ratio), 3) << " |\n";
  }
  md << "\nMedian ratio of parallel to sequential makespan over the generated scenes with a plan:";
  for (const auto& [config, values] : ratios)
    md << " " << config << " " << fixed(median(values), 3) << " (" << values.size() << " plans);";
  md << "\n";
}

}  // namespace

std::string writePipelineReport(const std::string& suite, const nlohmann::json& records,
                                const std::string& dir) {
  std::ostringstream csv;
  const std::vector<std::string> columns = {"scene",
                                            "config",
                                            "run",
                                            "seed",
                                            "outcome",
                                            "valid",
                                            "seconds",
                                            "seconds_sequencing",
                                            "seconds_arm_planning",
                                            "seconds_parallelization",
                                            "object_queries",
                                            "memo_hits",
                                            "arm_stage_attempts",
                                            "cspace_layers_built",
                                            "cspace_layers_reused",
                                            "makespan",
                                            "sequential_makespan"};
  for (std::size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i];
  csv << ",handoffs,swaps,regrasps\n";
  for (const auto& r : records) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      csv << (i ? "," : "");
      const auto& v = r.contains(columns[i]) ? r.at(columns[i]) : nlohmann::json();
      if (v.is_string())
        csv << v.get<std::string>();
      else if (!v.is_null())
        csv << v.dump();
    }
    const auto events = r.contains("events") ? r.at("events") : nlohmann::json::object();
    csv << "," << events.value("handoff", 0) << "," << events.value("swap", 0) << ","
        << events.value("regrasp", 0) << "\n";
  }

  // Medians per scene and configuration.
  std::map<std::pair<std::string, std::string>, std::vector<const nlohmann::json*>> groups;
  for (const auto& r : records)
    groups[{r.at("scene").get<std::string>(), r.at("config").get<std::string>()}].push_back(&r);
  std::ostringstream md;
  md << "# Pipeline benchmark `" << suite << "`\n\n"
     << "Sequencing, arm planning and parallelization per planner configuration; every plan is "
        "checked by the "
        "plan validator ('success' = a valid plan). Medians over runs.\n\n"
     << "| scene | config | success | total (s) | sequencing (s) | arm planning (s) | "
        "parallelization (s) | object "
        "queries | makespan (s) | sequential (s) | ratio | handoffs | swaps |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [key, runs] : groups) {
    std::vector<double> total, seq, arm, par, queries, makespan, sequential, handoffs, swaps;
    int ok = 0;
    for (const auto* r : runs) {
      ok += r->at("success").get<bool>();
      if (!r->contains("seconds")) continue;  // a generated scene the generator gave up on
      total.push_back(r->at("seconds").get<double>());
      seq.push_back(r->at("seconds_sequencing").get<double>());
      arm.push_back(r->at("seconds_arm_planning").get<double>());
      par.push_back(r->at("seconds_parallelization").get<double>());
      queries.push_back(r->at("object_queries").get<double>());
      if (r->contains("makespan")) {
        makespan.push_back(r->at("makespan").get<double>());
        sequential.push_back(r->at("sequential_makespan").get<double>());
        handoffs.push_back(r->at("events").value("handoff", 0));
        swaps.push_back(r->at("events").value("swap", 0));
      }
    }
    const double m = median(makespan), s = median(sequential);
    md << "| " << key.first << " | " << key.second << " | " << ok << "/" << runs.size() << " | "
       << fixed(median(total), 3) << " | " << fixed(median(seq), 3) << " | "
       << fixed(median(arm), 3) << " | " << fixed(median(par), 3) << " | "
       << fixed(median(queries), 0) << " | " << fixed(m, 1) << " | " << fixed(s, 1) << " | "
       << fixed(m / s, 3) << " | " << fixed(median(handoffs), 0) << " | " << fixed(median(swaps), 0)
       << " |\n";
  }
  std::uint64_t built = 0, reused = 0;
  for (const auto& r : records) {
    built += r.value("cspace_layers_built", std::uint64_t{0});
    reused += r.value("cspace_layers_reused", std::uint64_t{0});
  }
  md << "\nC-space reuse across queries (pf's certified configuration space; each run starts with "
        "an empty cache, and within a run the sequencer's queries share layers: the fixed "
        "obstacles per body, and each object held still at one pose): "
     << built << " layers built, " << reused << " found again, over " << records.size()
     << " runs.\n";
  writeScalingTable(records, md);
  const std::string text = md.str();
  writeFile(fs::path(dir) / "report.md", text);
  writeFile(fs::path(dir) / "pipeline.json", records.dump(1));
  writeFile(fs::path(dir) / "pipeline.csv", csv.str());
  return text;
}

bool buildPlannerArenaDatabase(const std::string& dir) {
  std::vector<std::string> logs;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".log") logs.push_back(entry.path().string());
  if (logs.empty()) return false;
  std::sort(logs.begin(), logs.end());
  const std::string db = (fs::path(dir) / "benchmark.db").string();
  fs::remove(db);
  std::string command = "ompl_benchmark_statistics";
  for (const auto& log : logs) command += " " + shellQuote(log);
  command += " -d " + shellQuote(db) + " > " +
             shellQuote((fs::path(dir) / "ompl_benchmark_statistics.out").string()) + " 2>&1";
  if (std::system(command.c_str()) != 0 || !fs::exists(db)) {
    std::fprintf(stderr,
                 "mamp bench: ompl_benchmark_statistics failed (package ompl-demos); see %s\n",
                 (fs::path(dir) / "ompl_benchmark_statistics.out").c_str());
    return false;
  }
  return true;
}

bool drawPlots(const std::string& dir, const std::string& scriptPath) {
  if (!fs::exists(scriptPath)) return false;
  const std::string command = python() + " " + shellQuote(scriptPath) + " " + shellQuote(dir) +
                              " > " + shellQuote((fs::path(dir) / "plots.out").string()) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "mamp bench: plotting failed (python3-matplotlib); see %s\n",
                 (fs::path(dir) / "plots.out").c_str());
    return false;
  }
  return true;
}

}  // namespace mamp::bench
