#include "mamp/bench/results.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mamp::bench {

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = p * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  return values[below] + (position - below) * (values[above] - values[below]);
}

double median(std::vector<double> values) {
  return quantile(std::move(values), 0.5);
}

PlannerSummary summarize(const PlannerResults& results) {
  PlannerSummary s;
  std::vector<double> seconds, lengths, simplified, graph, potential, cspace;
  int solved = 0, proved = 0, notFound = 0;
  for (const auto& r : results.runs) {
    seconds.push_back(r.seconds);
    graph.push_back(r.graph);
    potential.push_back(r.potentialSeconds);
    cspace.push_back(r.cspaceSeconds);
    if (r.notFoundAtResolution) ++notFound;
    if (r.solved) {
      ++solved;
      lengths.push_back(r.length);
      simplified.push_back(r.simplifiedLength);
    }
    if (r.provedInfeasible) ++proved;
  }
  const double n = std::max<std::size_t>(1, results.runs.size());
  s.successRate = solved / n;
  s.provedInfeasibleRate = proved / n;
  s.notFoundAtResolutionRate = notFound / n;
  s.medianSeconds = median(seconds);
  s.p90Seconds = quantile(seconds, 0.9);
  s.medianLength = median(lengths);
  s.medianSimplifiedLength = median(simplified);
  s.medianGraph = median(graph);
  s.medianPotentialSeconds = median(potential);
  s.medianCSpaceSeconds = median(cspace);
  return s;
}

nlohmann::json toJson(const SuiteResults& results) {
  nlohmann::json queries = nlohmann::json::array();
  for (const auto& q : results.queries) {
    nlohmann::json planners = nlohmann::json::array();
    for (const auto& p : q.planners) {
      nlohmann::json runs = nlohmann::json::array();
      for (const auto& r : p.runs)
        runs.push_back({{"solved", r.solved},
                        {"proved_infeasible", r.provedInfeasible},
                        {"seconds", r.seconds},
                        {"length", r.length},
                        {"simplified_length", r.simplifiedLength},
                        {"graph", r.graph},
                        {"potential_seconds", r.potentialSeconds},
                        {"status", r.status},
                        {"not_found_at_resolution", r.notFoundAtResolution},
                        {"cspace_seconds", r.cspaceSeconds},
                        {"ompl_seconds", r.omplSeconds}});
      planners.push_back({{"label", p.label},
                          {"planner", p.plannerName},
                          {"anytime", p.anytime},
                          {"unsupported", p.unsupported},
                          {"params", p.params},
                          {"runs", runs}});
    }
    queries.push_back({{"label", q.label}, {"log", q.logFile}, {"planners", planners}});
  }
  return {{"suite", results.suite},
          {"kind", results.kind},
          {"runs", results.runs},
          {"time_limit", results.timeLimit},
          {"time_scale", results.timeScale},
          {"memory_limit", results.memoryLimit},
          {"objective", results.objective},
          {"warm", results.warm},
          {"seed", results.seed},
          {"shard", results.shard},
          {"queries", queries}};
}

SuiteResults suiteResultsFromJson(const nlohmann::json& j) {
  SuiteResults results;
  results.suite = j.at("suite").get<std::string>();
  results.kind = j.at("kind").get<std::string>();
  results.runs = j.at("runs").get<int>();
  results.timeLimit = j.at("time_limit").get<double>();
  results.timeScale = j.value("time_scale", 1.0);
  results.memoryLimit = j.value("memory_limit", 0.0);
  results.objective = j.value("objective", "");
  results.warm = j.value("warm", false);
  results.seed = j.at("seed").get<unsigned>();
  results.shard = j.at("shard").get<std::string>();
  for (const auto& q : j.at("queries")) {
    QueryResults query{q.at("label").get<std::string>(), q.at("log").get<std::string>(), {}};
    for (const auto& p : q.at("planners")) {
      PlannerResults planner;
      planner.label = p.at("label").get<std::string>();
      planner.plannerName = p.at("planner").get<std::string>();
      planner.anytime = p.at("anytime").get<bool>();
      planner.unsupported = p.value("unsupported", "");
      planner.params = p.at("params").get<std::map<std::string, std::string>>();
      for (const auto& r : p.at("runs"))
        planner.runs.push_back(
            {r.at("solved").get<bool>(), r.at("proved_infeasible").get<bool>(),
             r.at("seconds").get<double>(), r.at("length").get<double>(),
             r.at("simplified_length").get<double>(), r.at("graph").get<double>(),
             r.at("potential_seconds").get<double>(), r.at("status").get<std::string>(),
             r.value("not_found_at_resolution", false), r.value("cspace_seconds", 0.0),
             r.value("ompl_seconds", 0.0)});
      query.planners.push_back(std::move(planner));
    }
    results.queries.push_back(std::move(query));
  }
  return results;
}

}  // namespace mamp::bench
