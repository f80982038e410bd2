#include "import/omplapp_planners.h"

#include <map>
#include <set>

#include "mamp/core/input_error.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::import {

namespace {

/// OMPL.app's benchmark program (CFGBenchmark::allocPlanner, geometric problems) allocates
/// these OMPL planners; mamp's registry names them by their OMPL class names.
const std::map<std::string, std::string>& geometricPlanners() {
  static const std::map<std::string, std::string> names{{"rrt", "RRT"},
                                                        {"rrtconnect", "RRTConnect"},
                                                        {"lazyrrt", "LazyRRT"},
                                                        {"rrtstar", "RRTstar"},
                                                        {"lbtrrt", "LBTRRT"},
                                                        {"trrt", "TRRT"},
                                                        {"est", "EST"},
                                                        {"biest", "BiEST"},
                                                        {"projest", "ProjEST"},
                                                        {"sbl", "SBL"},
                                                        {"kpiece", "KPIECE1"},
                                                        {"bkpiece", "BKPIECE1"},
                                                        {"lbkpiece", "LBKPIECE1"},
                                                        {"prm", "PRM"},
                                                        {"lazyprm", "LazyPRM"},
                                                        {"prmstar", "PRMstar"},
                                                        {"lazyprmstar", "LazyPRMstar"},
                                                        {"spars", "SPARS"},
                                                        {"spars2", "SPARStwo"},
                                                        {"stride", "STRIDE"},
                                                        {"pdst", "PDST"},
                                                        {"fmt", "FMT"},
                                                        {"bfmt", "BFMT"},
                                                        {"aps", "AnytimePathShortening"},
                                                        {"cforest", "CForest"}};
  return names;
}

/// Why mamp's registry leaves out some of them.
const std::map<std::string, std::string>& leftOut() {
  static const std::map<std::string, std::string> reasons{
      {"LBTRRT",
       "mamp's registry leaves LBTRRT out: it publishes its solution only at the time "
       "limit"},
      {"SPARS", "SPARS (a sparse roadmap spanner) is not in mamp's planner registry"},
      {"SPARStwo", "SPARStwo (a sparse roadmap spanner) is not in mamp's planner registry"},
      {"AnytimePathShortening",
       "AnytimePathShortening (a meta-planner running other planners in threads) is not in "
       "mamp's planner registry"},
      {"CForest",
       "CForest (a meta-planner running several RRT* in threads) is not in mamp's "
       "planner registry"}};
  return reasons;
}

}  // namespace

std::string mampPlannerFor(const std::string& omplAppName, std::string& why) {
  if (omplAppName == "sycloprrt" || omplAppName == "syclopest") {
    why = "'" + omplAppName +
          "' is a control-based planner (OMPL.app allocates it for kinodynamic problems only)";
    return "";
  }
  const auto known = geometricPlanners().find(omplAppName);
  if (known == geometricPlanners().end()) {
    why = "OMPL.app's benchmark program knows no planner '" + omplAppName + "' (it skips it too)";
    return "";
  }
  if (const auto reason = leftOut().find(known->second); reason != leftOut().end()) {
    why = reason->second;
    return "";
  }
  if (!planners::findPlanner(known->second)) {
    why = known->second + " is not in mamp's planner registry";
    return "";
  }
  return known->second;
}

std::vector<MappedPlanner> mapOmplAppPlanners(const OmplAppProblem& problem) {
  std::vector<MappedPlanner> mapped;
  mapped.push_back({"pf", planners::PlannerSpec("pf"), ""});
  std::set<std::string> labels{"pf"};
  for (const auto& planner : problem.planners) {
    MappedPlanner m;
    const std::string type = mampPlannerFor(planner.type, m.notRun);
    m.label = !planner.label.empty() ? planner.label : !type.empty() ? type : planner.type;
    // OMPL.app would name two unlabelled instances alike; the report tells them apart.
    const std::string base = m.label;
    for (int copy = 2; !labels.insert(m.label).second; ++copy)
      m.label = base + " (" + std::to_string(copy) + ")";
    if (!type.empty()) {
      m.spec = planners::PlannerSpec(type, {problem.cfgFile, planner.line, 1});
      for (const auto& param : planner.params)
        m.spec.set(param.key, param.value, {problem.cfgFile, param.line, 1});
      try {
        planners::validatePlannerSpec(m.spec);
      } catch (const InputError& e) {
        m.notRun = "line " + std::to_string(e.line()) + ": " + e.problem();
      }
    }
    mapped.push_back(std::move(m));
  }
  return mapped;
}

}  // namespace mamp::import
