#include "mamp/planners/planner_registry.h"

#include <algorithm>
#include <cctype>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Exception.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/param_value_check.h"
#include "mamp/planners/potential_field.h"

namespace mamp::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

template <typename P>
PlannerEntry entry(std::string name, std::string description, bool anytime = false) {
  return {
      std::move(name), std::move(description), anytime,
      [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); }};
}

/// BIT* and ABIT* default to k-nearest graphs, under which OMPL insists on a "k" name prefix.
template <typename P>
PlannerEntry kNearestEntry(std::string name, std::string description) {
  return {name, std::move(description), true,
          [name](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
            return std::make_shared<P>(si, "k" + name);
          }};
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const auto& e : plannerEntries()) out.push_back(e.name);
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& problem) {
  throw InputError(where.file, where.line, where.column, problem);
}

}  // namespace

// Left out on purpose: LBTRRT and SST only publish their solution when the time limit ends (so
// they cannot be stopped at a first solution), and SST rarely lands exactly on a goal state.
const std::vector<PlannerEntry>& plannerEntries() {
  static const std::vector<PlannerEntry> entries = {
      entry<PotentialField>(
          "pf", "PotentialField: best-first search of a grid ordered by a potential (this paper)"),
      entry<og::RRT>("RRT", "Rapidly-exploring random tree"),
      entry<og::RRTConnect>("RRTConnect", "Bidirectional RRT with greedy connection"),
      entry<og::RRTstar>("RRTstar", "Asymptotically optimal RRT", true),
      entry<og::InformedRRTstar>("InformedRRTstar", "RRT* sampling the informed subset", true),
      entry<og::LazyRRT>("LazyRRT", "RRT checking edges only on a candidate solution"),
      entry<og::TRRT>("TRRT", "Transition-based RRT (cost maps)"),
      entry<og::BiTRRT>("BiTRRT", "Bidirectional transition-based RRT"),
      entry<og::PRM>("PRM", "Probabilistic roadmap (checks for a solution in a second thread)"),
      entry<og::PRMstar>("PRMstar", "Asymptotically optimal PRM", true),
      entry<og::LazyPRM>("LazyPRM", "PRM checking edges only on a candidate solution"),
      entry<og::LazyPRMstar>("LazyPRMstar", "Asymptotically optimal LazyPRM", true),
      entry<og::KPIECE1>("KPIECE1", "Kinodynamic planning by interior-exterior cell exploration"),
      entry<og::BKPIECE1>("BKPIECE1", "Bidirectional KPIECE"),
      entry<og::LBKPIECE1>("LBKPIECE1", "Lazy bidirectional KPIECE"),
      entry<og::EST>("EST", "Expansive space trees"),
      entry<og::BiEST>("BiEST", "Bidirectional EST"),
      entry<og::ProjEST>("ProjEST", "EST on a projection grid"),
      entry<og::SBL>("SBL", "Single-query bidirectional lazy planner"),
      kNearestEntry<og::BITstar>("BITstar", "Batch informed trees"),
      kNearestEntry<og::ABITstar>("ABITstar", "Advanced batch informed trees"),
      entry<og::AITstar>("AITstar", "Adaptively informed trees", true),
      entry<og::FMT>("FMT", "Fast marching tree (fixed number of samples)"),
      entry<og::BFMT>("BFMT", "Bidirectional fast marching tree"),
      entry<og::PDST>("PDST", "Path-directed subdivision tree"),
      entry<og::STRIDE>("STRIDE", "Search tree with resolution-independent density estimation"),
  };
  return entries;
}

const PlannerEntry* findPlanner(const std::string& name) {
  const std::string wanted = lower(name == "PotentialField" ? std::string("pf") : name);
  for (const auto& e : plannerEntries())
    if (e.name == name) return &e;
  for (const auto& e : plannerEntries())
    if (lower(e.name) == wanted) return &e;
  return nullptr;
}

ob::PlannerPtr createPlanner(const PlannerSpec& spec, const ob::SpaceInformationPtr& si) {
  const PlannerEntry* found = findPlanner(spec.type);
  if (!found) {
    const std::string near = nearestName(spec.type, names());
    fail(spec.where, "unknown planner '" + spec.type + "'" +
                         (near.empty() ? "" : "; did you mean '" + near + "'?") +
                         ". Valid planners: " + joined(names()));
  }
  ob::PlannerPtr planner = found->make(si);
  ob::ParamSet& params = planner->params();
  for (const auto& setting : spec.params) {
    if (!params.hasParam(setting.key)) {
      std::vector<std::string> valid;
      params.getParamNames(valid);
      const std::string near = nearestName(setting.key, valid);
      fail(setting.where, "planner " + found->name + " has no parameter '" + setting.key + "'" +
                              (near.empty() ? "" : "; did you mean '" + near + "'?") +
                              ". Valid parameters: " + joined(valid));
    }
    const std::string range = params[setting.key].getRangeSuggestion();
    if (const auto problem = paramValueProblem(range, setting.value))
      fail(setting.where, "planner " + found->name + " parameter " + setting.key + " = '" +
                              setting.value + "': " + *problem +
                              (range.empty() ? "" : " (suggested range " + range + ")"));
    bool accepted = false;
    std::string why;
    try {
      accepted = params.setParam(setting.key, setting.value);
    } catch (const std::exception& e) {
      why = std::string(": ") + e.what();
    }
    if (!accepted) {
      fail(setting.where, "planner " + found->name + " refuses " + setting.key + " = '" +
                              setting.value + "'" + why +
                              (range.empty() ? "" : " (suggested range " + range + ")"));
    }
  }
  return planner;
}

void validatePlannerSpec(const PlannerSpec& spec) {
  static const ob::SpaceInformationPtr standIn = [] {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    return si;
  }();
  createPlanner(spec, standIn);
}

}  // namespace mamp::planners
