// Loading plugins in-process: a good plugin's planner and potential work like built-in ones;
// every way a plugin can be wrong is refused with a message naming the plugin (each test runs in
// its own process, so the registry starts with the built-in planners only).
#include "mamp/planners/plugin_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "mamp/core/input_error.h"
#include "mamp/planners/path_query.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/planners/potential_field.h"
#include "mamp/planners/time_scale.h"
#include "mamp/plugin.h"
#include "support/object_query.h"

namespace mamp::planners {
namespace {

using test::testPlugin;
using ::testing::HasSubstr;

/// The InputError message of loading `path`, or "" when it loads.
std::string loadError(const std::string& path) {
  try {
    loadPlugin(path, SourceLocation("--plugin"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, APluginPlannerSolvesLikeABuiltInOne) {
  EXPECT_EQ(findPlanner("astar"), nullptr);
  const LoadedPlugin& plugin = loadPlugin(testPlugin("mamp_astar"));
  EXPECT_EQ(plugin.planners, std::vector<std::string>{"astar"});
  ASSERT_NE(findPlanner("astar"), nullptr);
  EXPECT_EQ(plannerOrigin("astar").kind, Origin::Kind::Plugin);
  EXPECT_EQ(plannerOrigin("astar").plugin, testPlugin("mamp_astar"));
  EXPECT_EQ(plannerEntries().back().name, "astar");

  // OBJ_2 cannot slide straight to its goal: the grid search has to find the way.
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_2");
  ASSERT_FALSE(q.si->checkMotion(q.start->get(), q.goal->get()));
  const QueryOutcome outcome =
      solvePathQuery(q.si, q.start->get(), q.goal->get(),
                     PlannerSpec("astar", {}, {{"weight", "2", {}}}), {10.0, false});
  ASSERT_TRUE(outcome.solved) << describeOutcome(outcome);
  EXPECT_GT(outcome.rawPath->getStateCount(), 10u);
  const auto& states = outcome.rawPath->getStates();
  for (std::size_t i = 0; i + 1 < states.size(); ++i)
    EXPECT_TRUE(q.si->checkMotion(states[i], states[i + 1]));
}

TEST(PluginLoader, WeightOneIsNoLongerThanAGreedierWeight) {
  loadPlugin(testPlugin("mamp_astar"));
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_2", true);
  const auto length = [&](const char* weight) {
    const auto outcome =
        solvePathQuery(q.si, q.start->get(), q.goal->get(),
                       PlannerSpec("astar", {}, {{"weight", weight, {}}}), {10.0, false});
    EXPECT_TRUE(outcome.solved) << weight;
    return outcome.rawLength;
  };
  // Plain A* finds the shortest grid path; weighting may only make it longer.
  EXPECT_LE(length("1"), length("3") + 1e-9);
}

TEST(PluginLoader, TheSameFileTwiceIsLoadedOnce) {
  const LoadedPlugin& first = loadPlugin(testPlugin("mamp_astar"));
  const std::string other = std::filesystem::path(testPlugin("mamp_astar")).parent_path().string() +
                            "/./libmamp_astar.so";
  const LoadedPlugin& second = loadPlugin(other);
  EXPECT_EQ(&first, &second);
  EXPECT_EQ(loadedPlugins().size(), 1u);
}

TEST(PluginLoader, NotAFileIsRefused) {
  const std::string missing = test::temporaryDirectory() + "/libnothing.so";
  EXPECT_THAT(loadError(missing), HasSubstr(missing + ": no such file"));
  const std::string folder = test::temporaryDirectory();
  EXPECT_THAT(loadError(folder), HasSubstr(folder + ": not a file"));
}

TEST(PluginLoader, NotASharedLibraryIsRefused) {
  const std::string text = test::temporaryDirectory() + "/libtext.so";
  std::ofstream(text) << "this is not a shared library\n";
  EXPECT_THAT(loadError(text), HasSubstr(text + ": not a shared library"));
  // An ELF file that is not loadable (a truncated copy of a real plugin).
  const std::string truncated = test::temporaryDirectory() + "/libtruncated.so";
  std::ifstream in(testPlugin("mamp_astar"), std::ios::binary);
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  std::ofstream(truncated, std::ios::binary) << head;
  EXPECT_THAT(loadError(truncated),
              HasSubstr(truncated + ": cannot be loaded as a shared library"));
}

TEST(PluginLoader, ALibraryWithoutEntryPointsIsRefused) {
  const std::string path = testPlugin("mamp_test_no_entry_point");
  EXPECT_THAT(loadError(path),
              HasSubstr(path + ": not a mamp plugin: it has no mamp_plugin_api_version()"));
}

TEST(PluginLoader, AnotherApiVersionIsRefused) {
  const std::string path = testPlugin("mamp_test_api_mismatch");
  const std::string error = loadError(path);
  EXPECT_THAT(error, HasSubstr(path + ": built for plugin API " +
                               std::to_string(MAMP_PLUGIN_API_VERSION + 41) + ", this mamp has " +
                               std::to_string(MAMP_PLUGIN_API_VERSION)));
  EXPECT_THAT(error, HasSubstr("--plugin"));  // where it was named
}

TEST(PluginLoader, ATakenNameIsRefusedNamingBothPlaces) {
  EXPECT_THAT(loadError(testPlugin("mamp_test_duplicate_builtin")),
              HasSubstr("planner 'rrtconnect' is built in as 'RRTConnect'"));
  EXPECT_EQ(findPlanner("rrtconnect")->name, "RRTConnect");  // nothing replaced

  loadPlugin(testPlugin("mamp_test_twin_a"));
  const std::string error = loadError(testPlugin("mamp_test_twin_b"));
  EXPECT_THAT(error, HasSubstr(testPlugin("mamp_test_twin_b") + ": planner 'twin'"));
  EXPECT_THAT(error, HasSubstr("already registered by plugin " + testPlugin("mamp_test_twin_a")));
  EXPECT_EQ(plannerOrigin("twin").plugin, testPlugin("mamp_test_twin_a"));
}

TEST(PluginLoader, ARegistrationThatThrowsIsRefused) {
  const std::string path = testPlugin("mamp_test_register_throws");
  EXPECT_THAT(loadError(path), HasSubstr(path + ": mamp_register_plugin threw: deliberate"));
}

TEST(PluginLoader, FoldersListTheirSharedLibrariesInNameOrder) {
  const std::string dir = test::temporaryDirectory();
  for (const char* name : {"libb.so", "liba.so", "notes.txt", "libc.so.1"})
    std::ofstream(dir + "/" + name) << "x";
  const auto found = pluginsInFolders(":" + dir + "::", SourceLocation("MAMP_PLUGIN_PATH"));
  EXPECT_EQ(found, (std::vector<std::string>{dir + "/liba.so", dir + "/libb.so"}));
  EXPECT_THROW(pluginsInFolders(dir + "/missing", SourceLocation("MAMP_PLUGIN_PATH")), InputError);
}

TEST(PluginLoader, EnvironmentFoldersAreLoaded) {
  const std::string dir = test::temporaryDirectory();
  std::filesystem::copy_file(testPlugin("mamp_astar"), dir + "/libmamp_astar.so");
  ::setenv("MAMP_PLUGIN_PATH", dir.c_str(), 1);
  loadPluginsFromEnvironment();
  ::unsetenv("MAMP_PLUGIN_PATH");
  EXPECT_NE(findPlanner("astar"), nullptr);
  EXPECT_EQ(plannerOrigin("astar").plugin, dir + "/libmamp_astar.so");
}

TEST(PluginLoader, APluginPotentialIsUsedByPf) {
  loadPlugin(testPlugin("mamp_test_potential"));
  ASSERT_NE(findPotential("test_distance"), nullptr);
  EXPECT_EQ(potentialOrigin("test_distance").kind, Origin::Kind::Plugin);
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_2");
  const auto planner = createPlanner(PlannerSpec("pf", {},
                                                 {{"potential", "test_distance", {}},
                                                  {"direct_connection", "0", {}},
                                                  {"position_cells", "64", {}},
                                                  {"theta_cells", "32", {}}}),
                                     q.si);
  EXPECT_EQ(planner->params().getParam("potential")->getValue(), "test_distance");
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(q.si);
  pdef->setStartAndGoalStates(q.start->get(), q.goal->get());
  planner->setProblemDefinition(pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(10.0 * plannerTimeScale()), ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto& pf = dynamic_cast<const PotentialField&>(*planner);
  EXPECT_EQ(pf.potential()->name(), "test_distance (plugin)");
  EXPECT_GT(pf.expandedCells(), 0u);
  // Back to one of pf's own.
  planner->params().setParam("potential", "distance");
  EXPECT_EQ(planner->params().getParam("potential")->getValue(), "distance");
  EXPECT_THROW(validatePlannerSpec(PlannerSpec("pf", {}, {{"potential", "nope", {}}})), InputError);
}

TEST(PluginLoader, ThrowingPlannersAreErrorsNamingPluginAndPlanner) {
  const std::string path = testPlugin("mamp_test_broken");
  loadPlugin(path);
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_3");
  const auto errorOf = [&](const char* planner) -> std::string {
    try {
      solvePathQuery(q.si, q.start->get(), q.goal->get(), PlannerSpec(planner), {1.0, false});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(errorOf("throws_in_factory"),
              HasSubstr(path + ": error: planner 'throws_in_factory' (plugin " + path +
                        "): its factory threw: deliberate failure in the factory"));
  EXPECT_THAT(errorOf("null_factory"), HasSubstr("its factory returned no planner"));
  EXPECT_THAT(errorOf("throws_in_solve"),
              HasSubstr("planner 'throws_in_solve' (plugin " + path +
                        ") threw in solve(): deliberate failure in solve"));
  EXPECT_THAT(errorOf("throws_int"), HasSubstr("threw in solve(): an exception that is not"));
}

TEST(PluginLoader, TheProgramRegistersPlannersInProcess) {
  registerPlanner({"my_rrtconnect", "RRTConnect registered by the test", false,
                   [](const ompl::base::SpaceInformationPtr& si) {
                     return std::make_shared<ompl::geometric::RRTConnect>(si);
                   }});
  EXPECT_EQ(plannerOrigin("my_rrtconnect").kind, Origin::Kind::Program);
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_3");
  EXPECT_TRUE(
      solvePathQuery(q.si, q.start->get(), q.goal->get(), PlannerSpec("my_rrtconnect"), {5.0, true})
          .solved);
  try {
    registerPlanner({"My_RRTConnect", "again", false, findPlanner("RRT")->make});
    FAIL() << "a taken name must be refused";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("already registered as 'my_rrtconnect' by this program"));
  }
  EXPECT_THROW(registerPlanner({"PotentialField", "", false, findPlanner("RRT")->make}),
               InputError);
  EXPECT_THROW(registerPlanner({"bad name", "", false, findPlanner("RRT")->make}), InputError);
  EXPECT_THROW(registerPlanner({"no_factory", "", false, {}}), InputError);
}

}  // namespace
}  // namespace mamp::planners
