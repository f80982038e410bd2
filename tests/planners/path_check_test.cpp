// The check every returned path goes through: each kind of unsound path is caught, a sound one
// passes, and a plugin planner lying about its path is rejected by solvePathQuery with a message
// naming it and its plugin.
#include "mamp/planners/path_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ompl/geometric/PathGeometric.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/path_query.h"
#include "mamp/planners/plugin_loader.h"
#include "support/object_query.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ::testing::HasSubstr;

class PathCheck : public ::testing::Test {
 protected:
  // OBJ_3 cannot slide straight to its goal: block_b is in the way.
  test::ObjectQuery q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_3");
  const ob::State* start() const { return q.start->get(); }
  const ob::State* goal() const { return q.goal->get(); }
  std::string problem(const og::PathGeometric& path) const {
    return pathProblem(*q.si, &path, start(), goal()).value_or("");
  }
};

TEST_F(PathCheck, APlannedPathIsSound) {
  const auto outcome = solvePathQuery(q.si, start(), goal(), PlannerSpec("pf"), {10.0, false});
  ASSERT_TRUE(outcome.solved);
  EXPECT_EQ(problem(*outcome.rawPath), "");
}

TEST_F(PathCheck, EachKindOfUnsoundPathIsCaught) {
  ASSERT_FALSE(q.si->checkMotion(start(), goal()));
  EXPECT_THAT(problem(og::PathGeometric(q.si, start(), goal())),
              HasSubstr("the motion from state 0"));
  EXPECT_THAT(problem(og::PathGeometric(q.si, start())), HasSubstr("ends at"));
  EXPECT_THAT(problem(og::PathGeometric(q.si, goal())), HasSubstr("starts at"));
  EXPECT_THAT(problem(og::PathGeometric(q.si)), HasSubstr("no states"));
  EXPECT_THAT(pathProblem(*q.si, nullptr, start(), goal()).value_or(""), HasSubstr("no path"));

  // A detour through a state inside an obstacle: the state itself is refused.
  ob::ScopedState<> inside(q.si);
  bool found = false;
  for (double x = 0.5; x < 30.0 && !found; x += 0.25)
    for (double y = 0.5; y < 30.0 && !found; y += 0.25) {
      setPose(inside.get(), Pose2{x, y, 0.0});
      found = q.si->satisfiesBounds(inside.get()) && !q.si->isValid(inside.get());
    }
  ASSERT_TRUE(found);
  og::PathGeometric detour(q.si, start(), inside.get());
  detour.append(goal());
  EXPECT_THAT(problem(detour), HasSubstr("state 1 of its path"));
}

TEST_F(PathCheck, APluginPathThroughAWallIsRejectedNamingThePlanner) {
  const std::string plugin = test::testPlugin("mamp_test_broken");
  loadPlugin(plugin);
  const auto rejection = [&](const char* planner) -> std::string {
    try {
      solvePathQuery(q.si, start(), goal(), PlannerSpec(planner), {1.0, true});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string wall = rejection("wall_walker");
  EXPECT_THAT(wall, HasSubstr(plugin + ": error: planner 'wall_walker' (plugin " + plugin +
                              ") returned a path that mamp rejects: the motion from state 0"));
  EXPECT_THAT(rejection("wrong_goal"), HasSubstr("'wrong_goal'"));
  EXPECT_THAT(rejection("wrong_goal"), HasSubstr("not at the goal"));
  EXPECT_THAT(rejection("no_path"), HasSubstr("reports a solution but gives no path"));
}

}  // namespace
}  // namespace mamp::planners
