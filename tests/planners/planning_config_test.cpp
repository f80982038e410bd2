#include "mamp/planners/planning_config.h"

#include <gtest/gtest.h>

#include "mamp/core/input_error.h"

namespace mamp::planners {
namespace {

PlanningConfig readOnto(const std::string& yaml, PlanningConfig base,
                        const std::vector<std::string>& later) {
  const YamlReader reader("config.yaml");
  readPlanningConfig(reader, reader.parse(yaml), base, later);
  return base;
}
PlanningConfig read(const std::string& yaml) {
  return readOnto(yaml, PlanningConfig(), {});
}

TEST(PlanningConfig, ReadsEveryKey) {
  const auto config = read(
      "object_planner: {type: pf, theta_cells: 32}\n"
      "arm_planner: RRTConnect\n"
      "time_limit: 2.5\n"
      "seed: 7\n"
      "collision_step: 0.05\n"
      "simplify: false\n");
  EXPECT_EQ(config.objectPlanner.type, "pf");
  ASSERT_EQ(config.objectPlanner.params.size(), 1u);
  EXPECT_EQ(config.objectPlanner.params[0].key, "theta_cells");
  EXPECT_EQ(config.objectPlanner.params[0].value, "32");
  EXPECT_EQ(config.objectPlanner.params[0].where.line, 1);
  EXPECT_EQ(config.armPlanner.type, "RRTConnect");
  EXPECT_DOUBLE_EQ(config.timeLimit, 2.5);
  EXPECT_EQ(config.seed, 7u);
  EXPECT_DOUBLE_EQ(config.collisionStep, 0.05);
  EXPECT_FALSE(config.simplify);
}

TEST(PlanningConfig, ALaterMappingWinsKeyByKey) {
  PlanningConfig scene =
      read("object_planner: {type: RRTConnect, range: 0.5}\ntime_limit: 5\nseed: 3\n");
  const PlanningConfig merged = readOnto("time_limit: 1\nobject_planner: pf\n", scene, {});
  EXPECT_DOUBLE_EQ(merged.timeLimit, 1.0);
  EXPECT_EQ(merged.seed, 3u);  // only set by the first
  EXPECT_EQ(merged.objectPlanner.type, "pf");
  EXPECT_TRUE(merged.objectPlanner.params.empty());  // the key is replaced as a whole
}

TEST(PlanningConfig, DefaultsUsePotentialFieldForBothStages) {
  const auto config = read("{}");
  EXPECT_EQ(config.objectPlanner.type, "pf");
  EXPECT_EQ(config.armPlanner.type, "pf");
  EXPECT_EQ(config.seed, 1u);
}

TEST(PlanningConfig, UnknownKeysAreErrorsWithASuggestion) {
  try {
    read("time_limit: 1\nobject_planer: pf\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 1);
    EXPECT_NE(std::string(e.what()).find("did you mean 'object_planner'"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(readOnto("max_joint_speed: 2\n", PlanningConfig(), {"max_joint_speed"}));
}

TEST(PlanningConfig, BadValuesAreErrorsAtTheirPlace) {
  EXPECT_THROW(read("time_limit: -1\n"), InputError);
  EXPECT_THROW(read("time_limit: soon\n"), InputError);
  EXPECT_THROW(read("seed: 0\n"), InputError);
  EXPECT_THROW(read("simplify: maybe\n"), InputError);
  EXPECT_THROW(read("object_planner: [pf]\n"), InputError);
  EXPECT_THROW(read("object_planner: {range: 1}\n"), InputError);  // no type
  try {
    const auto config = read("object_planner: {type: RRTConnect, range: far}\n");
    validatePlanningConfig(config, Aabb2{{0, 0}, {20, 14}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "config.yaml");
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("range"), std::string::npos);
  }
}

TEST(PlanningConfig, PlannerMappingsRejectDuplicateAndNonScalarKeys) {
  try {
    read("object_planner: {type: pf, theta_cells: 64, theta_cells: 8}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate key 'theta_cells'"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 1);
  }
  EXPECT_THROW(read("object_planner: {type: pf, type: RRT}\n"), InputError);
  try {
    read("object_planner: {type: pf, [a]: 1}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be a parameter name"), std::string::npos)
        << e.what();
  }
}

// The step and clearance are lengths: they must suit the workspace they are used in.
TEST(PlanningConfig, CollisionStepAndClearanceMustSuitTheWorkspace) {
  const Aabb2 workspace{{0, 0}, {20, 14}};  // shorter side 14
  EXPECT_NO_THROW(validatePlanningConfig(read("collision_step: 0.05\n"), workspace));
  EXPECT_NO_THROW(validatePlanningConfig(read("collision_step: 3.5\nclearance: 3.5\n"), workspace));
  for (const char* yaml : {"collision_step: 1e-9\n", "collision_step: 0.0013\n",
                           "collision_step: 3.6\n", "collision_step: 1000\n", "clearance: 3.6\n"}) {
    SCOPED_TRACE(yaml);
    try {
      validatePlanningConfig(read(yaml), workspace);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "config.yaml");
      EXPECT_EQ(e.line(), 1);
      EXPECT_NE(std::string(e.what()).find("shorter side is 14"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mamp::planners
