#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "mamp/bench/suite_runner.h"
#include "mamp/core/input_error.h"
#include "mamp/planners/path_check.h"
#include "mamp/planners/path_length_objective.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/planners/potential_field.h"
#include "mamp/planners/time_scale.h"
#include "progress_bar.h"
#include "solve_timer.h"

namespace mamp::bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace {

std::string plannerName(const std::string& label) {
  std::string name;
  for (char c : label) name += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  while (name.find("__") != std::string::npos) name.replace(name.find("__"), 2, "_");
  while (!name.empty() && name.back() == '_') name.pop_back();
  return name;
}

double number(const ot::Benchmark::RunProperties& run, const std::string& key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return 0.0;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return 0.0;
  }
}

/// Every path a planner returns is checked as solvePathQuery checks it (planners/path_check.h).
void recordPathCheck(const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
  const auto& pdef = planner->getProblemDefinition();
  const auto* goal = dynamic_cast<const ob::GoalState*>(pdef->getGoal().get());
  const bool accepted =
      pdef->hasExactSolution() && goal && pdef->getStartStateCount() > 0 &&
      !planners::pathProblem(*planner->getSpaceInformation(), pdef->getSolutionPath().get(),
                             pdef->getStartState(0), goal->getState());
  run["path accepted BOOLEAN"] = accepted ? "1" : "0";
}

RunRecord recordOf(const ot::Benchmark::RunProperties& run) {
  RunRecord r;
  // OMPL counts approximate solutions as solved; only exact ones are solutions here.
  const int status = static_cast<int>(number(run, "status ENUM"));
  // Only paths that pass the check of planners/path_check.h count (a plugin's planner may lie).
  const bool rejected = status == ob::PlannerStatus::EXACT_SOLUTION &&
                        !(number(run, "correct solution BOOLEAN") > 0.5 &&
                          number(run, "path accepted BOOLEAN") > 0.5);
  r.solved = status == ob::PlannerStatus::EXACT_SOLUTION && !rejected;
  r.provedInfeasible = number(run, "proved infeasible BOOLEAN") > 0.5;
  // The solve itself when timed by SolveTimer (every planner here), else OMPL's window.
  r.omplSeconds = number(run, "time REAL");
  r.seconds = run.count("solve time REAL") ? number(run, "solve time REAL") : r.omplSeconds;
  r.length = r.solved ? number(run, "solution length REAL") : 0.0;
  r.simplifiedLength = r.solved ? number(run, "simplified solution length REAL") : 0.0;
  if (r.solved && r.simplifiedLength <= 0.0) r.simplifiedLength = r.length;
  r.graph = run.count("expanded cells INTEGER") ? number(run, "expanded cells INTEGER")
                                                : number(run, "graph states INTEGER");
  r.potentialSeconds = number(run, "nf1 time REAL");
  r.cspaceSeconds = number(run, "cspace time REAL");
  r.notFoundAtResolution = number(run, "not found at resolution BOOLEAN") > 0.5;
  r.status = r.provedInfeasible ? "proved infeasible"
             : rejected         ? "rejected path"
             : r.notFoundAtResolution
                 ? "not found at this resolution"
                 : ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(status)).asString();
  return r;
}

/// The suite's objective on the query's space, or nullptr for the planners' own defaults.
ob::OptimizationObjectivePtr objectiveFor(const Suite& suite, const ob::SpaceInformationPtr& si) {
  ob::OptimizationObjectivePtr objective;
  if (suite.objective == "length")
    objective = std::make_shared<planners::PathLengthObjective>(si);
  else if (suite.objective == "mechanical_work")
    objective = std::make_shared<ob::MechanicalWorkOptimizationObjective>(si);
  else if (suite.objective == "max_min_clearance")
    objective = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
  else if (!suite.objective.empty())
    throw InputError(suite.file, 0, 0, "unknown objective '" + suite.objective + "'");
  if (objective && suite.objectiveThreshold)
    objective->setCostThreshold(ob::Cost(*suite.objectiveThreshold));
  if (!objective && suite.firstSolution) {
    // Path length (with mamp's informed sampler: path_length_objective.h) at a threshold any
    // path meets: anytime planners stop at their first solution instead of spending the whole
    // time limit improving it. Without first_solution there is no objective at all, as in
    // OMPL.app: each planner builds its own default (PRM's, for one, stops at a first solution).
    objective = std::make_shared<planners::PathLengthObjective>(si);
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  }
  return objective;
}

std::string describeObjective(const Suite& suite) {
  std::ostringstream threshold;
  if (suite.objectiveThreshold)
    threshold << *suite.objectiveThreshold;
  else
    threshold << "OMPL's default";
  if (!suite.objective.empty())
    return "objective " + suite.objective + ", cost threshold " + threshold.str() +
           " (anytime planners run until they reach it or the time limit)";
  if (suite.firstSolution)
    return "first solution (path length with cost threshold infinity; BIT*'s "
           "stop_on_each_solution_improvement)";
  return "no objective: each planner's default, as OMPL.app's benchmark sets none (planners "
         "that optimise path length then run until the time limit)";
}

}  // namespace

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("k");
    n = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("n");
  } catch (const std::exception&) {
    throw InputError("--shard", 0, 0, "'" + text + "': expected k/N, e.g. 2/8");
  }
  if (n < 1 || k < 1 || k > n)
    throw InputError("--shard", 0, 0, "'" + text + "': need 1 <= k <= N");
  return {k - 1, n};
}

SuiteResults runOmplSuite(const Suite& suite, const RunOptions& options) {
  std::vector<BenchQuery> queries = buildQueries(suite, options.omplappDir);
  if (options.extraQueries) {
    auto extra = options.extraQueries(suite, options.omplappDir);
    for (auto& q : extra) queries.push_back(std::move(q));
  }
  const int runs = options.runs.value_or(suite.runs);
  const double timeLimit = options.timeLimit.value_or(suite.timeLimit);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < queries.size(); ++i)
    if (static_cast<int>(i % options.shardCount) == options.shardIndex) mine.push_back(i);

  SuiteResults results;
  results.suite = suite.name;
  results.kind = "ompl";
  results.runs = runs;
  results.timeLimit = timeLimit;
  results.timeScale = planners::plannerTimeScale();
  results.memoryLimit = suite.memoryLimit;
  results.objective = describeObjective(suite);
  results.warm = suite.warm;
  results.seed = suite.seed;
  if (options.shardCount > 1)
    results.shard =
        std::to_string(options.shardIndex + 1) + "/" + std::to_string(options.shardCount);

  ProgressBar progress(mine.size() * suite.planners.size() * static_cast<std::size_t>(runs),
                       options.progress);
  std::filesystem::create_directories(options.outputDir);
  for (std::size_t index : mine) {
    BenchQuery& query = queries[index];
    og::SimpleSetup setup(query.si);
    setup.setStartAndGoalStates(*query.start, *query.goal, query.goalThreshold);
    if (auto objective = objectiveFor(suite, query.si)) setup.setOptimizationObjective(objective);
    ot::Benchmark benchmark(setup, query.experiment);
    std::vector<ob::PlannerPtr> planners;
    std::vector<std::string> unsupported(suite.planners.size());
    for (std::size_t i = 0; i < suite.planners.size(); ++i) {
      const auto& p = suite.planners[i];
      if (!p.notRun.empty()) {
        unsupported[i] = p.notRun;
        planners.push_back(nullptr);
        for (std::size_t r = 0; r < static_cast<std::size_t>(runs); ++r)
          progress.step(query.experiment);
        continue;
      }
      // Some planners refuse some spaces at setup (BIT*'s informed sampler wants RealVector, SE(2)
      // or SE(3), not an arm's SO(2) joints): such a planner is reported, not run.
      try {
        ob::PlannerPtr trial = planners::createPlanner(p.spec, query.si);
        trial->setProblemDefinition(setup.getProblemDefinition());
        trial->setup();
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        unsupported[i] = e.what();
        planners.push_back(nullptr);
        for (std::size_t r = 0; r < static_cast<std::size_t>(runs); ++r)
          progress.step(query.experiment);
        continue;
      }
      ob::PlannerPtr planner =
          std::make_shared<SolveTimer>(planners::createPlanner(p.spec, query.si));
      planner->setName(plannerName(p.label));
      if (suite.firstSolution && suite.objective.empty() &&
          planner->params().hasParam("stop_on_each_solution_improvement"))
        planner->params().setParam("stop_on_each_solution_improvement", "1");
      if (suite.warm && planner->params().hasParam("keep_cache"))
        planner->params().setParam("keep_cache", "1");
      benchmark.addPlanner(planner);
      planners.push_back(planner);
    }
    benchmark.setPreRunEvent([&](const ob::PlannerPtr& planner) {
      progress.step(query.experiment + " " + planner->getName());
    });
    benchmark.setPostRunEvent([](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
      recordPathCheck(planner, run);
      const auto& timer = static_cast<const SolveTimer&>(*planner);
      std::ostringstream solveTime;  // to_string's six decimals would round a 20 us run
      solveTime << std::setprecision(9) << timer.lastSolveSeconds();
      run["solve time REAL"] = solveTime.str();
      if (const auto* pf = dynamic_cast<const planners::PotentialField*>(timer.inner().get())) {
        const auto& c = pf->counts();
        run["expanded cells INTEGER"] = std::to_string(c.expanded);
        run["nf1 time REAL"] = std::to_string(c.potentialSeconds);
        run["cspace time REAL"] = std::to_string(c.cspaceSeconds);
        run["validity checks INTEGER"] = std::to_string(c.validityChecks);
        run["cells certified INTEGER"] = std::to_string(c.cellsCertified);
        run["motions certified INTEGER"] = std::to_string(c.motionsCertified);
        run["free moves INTEGER"] = std::to_string(c.freeMoves);
        run["split cells INTEGER"] = std::to_string(c.splits);
        run["cspace layers built INTEGER"] = std::to_string(c.layersBuilt);
        run["cspace layers reused INTEGER"] = std::to_string(c.layersReused);
        run["proved infeasible BOOLEAN"] = pf->provedInfeasible() ? "1" : "0";
        run["not found at resolution BOOLEAN"] =
            pf->answer() == planners::PotentialFieldAnswer::NotFoundAtResolution ? "1" : "0";
      }
    });
    ot::Benchmark::Request request(
        timeLimit * results.timeScale, suite.memoryLimit, static_cast<unsigned>(runs), 0.05,
        /*displayProgress=*/false, /*saveConsoleOutput=*/false, suite.simplify);
    benchmark.benchmark(request);
    const std::string log =
        (std::filesystem::path(options.outputDir) / (query.experiment + ".log")).string();
    benchmark.saveResultsToFile(log.c_str());

    QueryResults qr{query.label, std::filesystem::path(log).filename().string(), {}};
    const auto& experiment = benchmark.getRecordedExperimentData();
    std::size_t ran = 0;  // index among the planners the benchmark ran
    for (std::size_t p = 0; p < planners.size(); ++p) {
      PlannerResults pr;
      pr.label = suite.planners[p].label;
      const auto* entry = planners::findPlanner(suite.planners[p].spec.type);
      pr.anytime = entry && entry->anytime;
      if (!planners[p]) {
        pr.plannerName = pr.label;
        pr.unsupported = unsupported[p];
      } else {
        pr.plannerName = planners[p]->getName();
        planners[p]->params().getParams(pr.params);
        for (const auto& run : experiment.planners[ran].runs) pr.runs.push_back(recordOf(run));
        ++ran;
      }
      qr.planners.push_back(std::move(pr));
    }
    results.queries.push_back(std::move(qr));
  }
  return results;
}

}  // namespace mamp::bench
