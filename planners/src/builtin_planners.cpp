#include "builtin_planners.h"

#include <memory>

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

std::string potentialNames() {
  std::string text;
  for (const auto& p : potentialEntries()) text += (text.empty() ? "" : ", ") + p.name;
  return text;
}

/// Re-declares pf's `potential` parameter so that it also takes registered potentials: their
/// factory makes the potential pf then uses in place of its own choice.
void acceptRegisteredPotentials(PotentialField& pf) {
  auto registeredName = std::make_shared<std::string>();  // empty: one of pf's own
  PotentialField* planner = &pf;                          // the parameter lives inside the planner
  pf.params().declareParam<std::string>(
      "potential",
      [planner, registeredName](const std::string& name) {
        if (const PotentialEntry* registered = findPotential(name)) {
          GridPotentialPtr potential;
          try {
            potential = registered->make(planner->getSpaceInformation());
          } catch (const std::exception& e) {
            throw ompl::Exception("potential '" + name + "' (" + potentialOrigin(name).describe() +
                                  "): its factory threw: " + e.what());
          }
          if (!potential)
            throw ompl::Exception("potential '" + name + "' (" + potentialOrigin(name).describe() +
                                  "): its factory returned no potential");
          planner->setPotential(std::move(potential));
          *registeredName = name;
          return;
        }
        try {
          planner->setPotentialName(name);
        } catch (const ompl::Exception&) {
          throw ompl::Exception("potential must be one of " + potentialNames() + "; got '" + name +
                                "'");
        }
        planner->setPotential(nullptr);
        registeredName->clear();
      },
      [planner, registeredName] {
        return registeredName->empty() ? planner->getPotentialName() : *registeredName;
      });
}

ob::PlannerPtr makePotentialField(const ob::SpaceInformationPtr& si) {
  auto pf = std::make_shared<PotentialField>(si);
  acceptRegisteredPotentials(*pf);
  return pf;
}

}  // namespace

// Left out on purpose: LBTRRT and SST only publish their solution when the time limit ends (so
// they cannot be stopped at a first solution), and SST rarely lands exactly on a goal state.
std::vector<PlannerEntry> builtInPlanners() {
  return {
      {"pf", "PotentialField: best-first search of a grid ordered by a potential (this paper)",
       false, makePotentialField},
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
}

std::vector<PotentialEntry> builtInPotentials() {
  return {
      {"auto",
       "workspace_nf1 for a rigid body in SE(2), grid_nf1 when every axis is an angle, "
       "else distance",
       {}},
      {"workspace_nf1", "NF1 wavefronts of two control points on a workspace bitmap", {}},
      {"grid_nf1", "NF1 distances over the search grid itself, worked out as the search asks", {}},
      {"distance", "the distance to the goal", {}},
  };
}

}  // namespace mamp::planners
