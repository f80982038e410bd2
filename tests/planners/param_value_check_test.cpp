// Planner parameter values are checked against their range suggestions before OMPL parses them.
#include "mamp/planners/param_value_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::planners {
namespace {

using ::testing::HasSubstr;

TEST(ParamValueCheck, FlagsTakeZeroOneTrueOrFalse) {
  for (const char* ok : {"0", "1", "true", "False"}) EXPECT_FALSE(paramValueProblem("0,1", ok));
  for (const char* bad : {"7", "yes", "", "1.0"}) EXPECT_TRUE(paramValueProblem("0,1", bad)) << bad;
}

TEST(ParamValueCheck, WholeNumberRangesNeedWholeNumbers) {
  EXPECT_FALSE(paramValueProblem("4:1:4096", "64"));
  EXPECT_THAT(*paramValueProblem("4:1:4096", "64abc"), HasSubstr("expected a number"));
  EXPECT_THAT(*paramValueProblem("4:1:4096", "1e2"), HasSubstr("whole number"));
  EXPECT_THAT(*paramValueProblem("4:1:4096", "6.5"), HasSubstr("whole number"));
  EXPECT_THAT(*paramValueProblem("4:1:4096", "-5"), HasSubstr("at least 0"));
  EXPECT_FALSE(paramValueProblem("8:1000", "0"));  // OMPL's "automatic" below the suggestion
}

TEST(ParamValueCheck, RealRanges) {
  EXPECT_FALSE(paramValueProblem("0.:1.:10000.", "0.5"));
  EXPECT_FALSE(paramValueProblem("0.:1.:10000.", "20000"));  // beyond a suggestion is allowed
  EXPECT_THAT(*paramValueProblem("0.:1.:10000.", "-5"), HasSubstr("at least 0"));
  EXPECT_THAT(*paramValueProblem("0.:1.:10000.", "nan"), HasSubstr("expected a number"));
  EXPECT_THAT(*paramValueProblem("0.:.05:1.", "7"), HasSubstr("between 0. and 1."));
  EXPECT_FALSE(paramValueProblem("0.:.05:1.", "1"));
}

TEST(ParamValueCheck, NamesAndUnknownSuggestionsAreLeftToThePlanner) {
  EXPECT_FALSE(paramValueProblem("", "anything"));
  EXPECT_FALSE(paramValueProblem("auto,workspace_nf1", "grid_nf1"));
}

TEST(ParamValueCheck, TheRegistryRefusesBadValuesAtTheirPlace) {
  const std::vector<std::pair<PlannerSpec, std::string>> cases = {
      {PlannerSpec("pf", {"--param"}, {{"theta_cells", "64abc", {"--param theta_cells=64abc"}}}),
       "expected a number"},
      {PlannerSpec("pf", {"--param"}, {{"direct_connection", "7", {"--param"}}}), "0, 1"},
      {PlannerSpec("RRTConnect", {"suite.yaml", 3, 5}, {{"range", "-5", {"suite.yaml", 3, 30}}}),
       "at least 0"},
      {PlannerSpec("KPIECE1", {"x"}, {{"goal_bias", "7", {"x"}}}), "between"},
  };
  for (const auto& [spec, message] : cases) {
    SCOPED_TRACE(spec.type + " " + spec.params[0].key + "=" + spec.params[0].value);
    try {
      validatePlannerSpec(spec);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
      EXPECT_EQ(e.file(), spec.params[0].where.file);
    }
  }
}

}  // namespace
}  // namespace mamp::planners
