#include "mamp/planners/planner_registry.h"

#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/path_query.h"
#include "support/object_query.h"
#include "support/test_budget.h"

namespace mamp::planners {
namespace {

TEST(PlannerRegistry, HoldsThePaperPlannerAndTheRequiredOmplPlanners) {
  for (const char* name :
       {"pf", "RRT", "RRTConnect", "RRTstar", "PRM", "PRMstar", "LazyPRM", "KPIECE1", "BKPIECE1",
        "LBKPIECE1", "EST", "BiEST", "SBL", "BITstar", "FMT"})
    EXPECT_NE(findPlanner(name), nullptr) << name;
  EXPECT_EQ(findPlanner("PotentialField"), findPlanner("pf"));
  EXPECT_EQ(findPlanner("rrtconnect"), findPlanner("RRTConnect"));
  EXPECT_EQ(findPlanner("NoSuchPlanner"), nullptr);
}

// One easy query (a straight slide with nothing in the way) on one SpaceInformation: every planner
// in the registry must solve it, and its path must be valid under that same SpaceInformation.
TEST(PlannerRegistry, EveryPlannerSolvesAnEasyQueryOnTheSameSpaceInformation) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_1");
  for (const auto& entry : plannerEntries()) {
    // OMPL 1.5's LazyPRM::solve (LazyPRMstar's too) leaks states it allocates: LeakSanitizer
    // stops the run. With fast unwinding the stack ends in OMPL's allocState, so no suppression
    // can name LazyPRM without also hiding leaks of ours; under the sanitizers both are left out
    // here only.
    if (entry.name.rfind("LazyPRM", 0) == 0 && test::sanitized()) continue;
    PlannerSpec spec(entry.name);
    // The query is a straight slide: make pf search its grid rather than connect directly.
    if (entry.name == "pf") spec.params.push_back({"direct_connection", "0", {}});
    const QueryOutcome outcome =
        solvePathQuery(q.si, q.start->get(), q.goal->get(), spec, {10.0, false});
    ASSERT_TRUE(outcome.solved) << entry.name << ": " << describeOutcome(outcome);
    auto& path = *outcome.rawPath;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
      EXPECT_TRUE(q.si->checkMotion(path.getStates()[i], path.getStates()[i + 1])) << entry.name;
    EXPECT_EQ(q.si->distance(path.getStates().back(), q.goal->get()), 0.0) << entry.name;
    if (entry.name == "pf") {
      EXPECT_GT(outcome.expandedCells, 0u);
    }
  }
}

TEST(PlannerRegistry, AnUnknownPlannerIsAnErrorListingTheValidNames) {
  const PlannerSpec spec("RRTConect", SourceLocation("config.yaml", 3, 19));
  try {
    validatePlannerSpec(spec);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "config.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 19);
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown planner 'RRTConect'"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'RRTConnect'"), std::string::npos) << what;
    EXPECT_NE(what.find("BITstar"), std::string::npos) << what;  // the list of valid names
  }
}

TEST(PlannerRegistry, AnUnknownParameterIsAnErrorListingTheValidOnes) {
  const PlannerSpec spec("RRTConnect", {}, {{"rnage", "0.5", SourceLocation("config.yaml", 4, 5)}});
  try {
    validatePlannerSpec(spec);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(what.find("no parameter 'rnage'"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'range'"), std::string::npos) << what;
    EXPECT_NE(what.find("intermediate_states"), std::string::npos) << what;
  }
}

TEST(PlannerRegistry, AValueThePlannerRefusesIsAnError) {
  const auto spec = [](const char* type, const char* key, const char* value) {
    return PlannerSpec(type, {}, {{key, value, SourceLocation("--param")}});
  };
  EXPECT_THROW(validatePlannerSpec(spec("RRTConnect", "range", "far")), InputError);
  EXPECT_THROW(validatePlannerSpec(spec("pf", "potential", "nf9")), InputError);
  EXPECT_THROW(validatePlannerSpec(spec("pf", "arbitration", "max")), InputError);
  EXPECT_NO_THROW(validatePlannerSpec(spec("pf", "arbitration", "min_eps_max")));
  EXPECT_NO_THROW(validatePlannerSpec(spec("pf", "theta_cells", "32")));
  EXPECT_NO_THROW(validatePlannerSpec(spec("RRTConnect", "range", "0.5")));
}

TEST(PlannerRegistry, ParametersReachThePlanner) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_1");
  const auto planner = createPlanner(PlannerSpec("RRTConnect", {}, {{"range", "0.75", {}}}), q.si);
  EXPECT_EQ(planner->params().getParam("range")->getValue(), "0.75");
  const auto pf = createPlanner(
      PlannerSpec("pf", {}, {{"position_cells", "64", {}}, {"direct_connection", "0", {}}}), q.si);
  EXPECT_EQ(pf->params().getParam("position_cells")->getValue(), "64");
  EXPECT_EQ(pf->params().getParam("direct_connection")->getValue(), "0");
}

}  // namespace
}  // namespace mamp::planners
