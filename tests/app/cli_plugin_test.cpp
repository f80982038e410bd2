// Plugins through the mamp program: --plugin, `plugins:` in configurations and scenes (relative
// to their file), MAMP_PLUGIN_PATH; a plugin planner planning koga1992 into a plan the validator
// accepts; and every bad plugin an exit 2 with its reason, never a crash or an invalid plan.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mamp/plugin.h"
#include "support/test_paths.h"

namespace mamp::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string koga() {
  return sourcePath("scenes/koga1992.yaml");
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A folder holding a copy of the A* plugin in lib/, so that relative paths can be tested.
std::string folderWithAstar() {
  const std::string dir = temporaryDirectory();
  fs::create_directory(dir + "/lib");
  fs::copy_file(testPlugin("mamp_astar"), dir + "/lib/libmamp_astar.so");
  return dir;
}

TEST(CliPlugin, PlannersListsAPluginPlannerWithItsParametersAndItsPlugin) {
  const auto r = runMamp("planners --plugin " + testPlugin("mamp_astar") + " --plugin " +
                         testPlugin("mamp_test_potential"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("\nastar\n  Weighted A*"));
  EXPECT_THAT(r.output, HasSubstr("  from plugin " + testPlugin("mamp_astar") + "\n"));
  EXPECT_THAT(r.output, HasSubstr("    weight = 1.5   (1.:0.1:10.)"));
  EXPECT_THAT(r.output, HasSubstr("    position_cells = 64"));
  EXPECT_THAT(r.output, HasSubstr("  test_distance: the distance to the goal (test plugin)  (from "
                                  "plugin " +
                                  testPlugin("mamp_test_potential") + ")"));
  EXPECT_THAT(r.output, HasSubstr("  grid_nf1: "));
  const auto names = runMamp("planners --names");
  EXPECT_THAT(names.output, Not(HasSubstr("astar")));
}

TEST(CliPlugin, APluginPlannerPlansKogaIntoAValidPlan) {
  const std::string dir = temporaryDirectory();
  const auto planned =
      runMamp("plan " + koga() + " --plugin " + testPlugin("mamp_astar") + " --config " +
              sourcePath("examples/astar_plugin/astar.yaml") + " -o " + dir + "/plan.json");
  ASSERT_EQ(planned.exitCode, 0) << planned.output;
  EXPECT_THAT(planned.output, HasSubstr("sequence    OBJ_3, OBJ_1, OBJ_2"));
  const auto validated = runMamp("validate " + koga() + " " + dir + "/plan.json");
  EXPECT_EQ(validated.exitCode, 0) << validated.output;
  EXPECT_THAT(validated.output, HasSubstr("): no violations"));
}

TEST(CliPlugin, AConfigurationsPluginsAreRelativeToItsFile) {
  const std::string dir = folderWithAstar();
  std::ofstream(dir + "/astar.yaml") << "plugins: [lib/libmamp_astar.so]\nobject_planner: astar\n";
  const auto r = runMamp("query " + koga() + " --object OBJ_2 --config " + dir + "/astar.yaml");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("OBJ_2 (others at initial) with astar"));
  EXPECT_THAT(r.output, HasSubstr("status   solved"));
}

TEST(CliPlugin, AScenesPlanningBlockLoadsPluginsRelativeToTheScene) {
  const std::string dir = folderWithAstar();
  std::string scene = readText(koga());
  const auto at = scene.find("planning: {}");
  ASSERT_NE(at, std::string::npos);
  scene.replace(at, 12, "planning: {plugins: [lib/libmamp_astar.so], object_planner: astar}");
  std::ofstream(dir + "/scene.yaml") << scene;
  const auto r = runMamp("query " + dir + "/scene.yaml --object OBJ_2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("with astar"));
}

TEST(CliPlugin, ABadPluginInAConfigurationIsAnErrorAtItsPlace) {
  const std::string dir = temporaryDirectory();
  std::ofstream(dir + "/bad.yaml") << "object_planner: pf\nplugins:\n  - missing.so\n";
  const auto r = runMamp("plan " + koga() + " --config " + dir + "/bad.yaml");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr(dir + "/bad.yaml:3:5: error: " + dir + "/missing.so: no such file"));
}

TEST(CliPlugin, MampPluginPathFoldersAreLoaded) {
  const std::string dir = folderWithAstar();
  ::setenv("MAMP_PLUGIN_PATH", (dir + "/lib").c_str(), 1);
  const auto r = runMamp("planners --names");
  ::setenv("MAMP_PLUGIN_PATH", (dir + "/nowhere").c_str(), 1);
  const auto bad = runMamp("planners --names");
  ::unsetenv("MAMP_PLUGIN_PATH");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("\nastar\n"));
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_THAT(bad.output,
              HasSubstr("MAMP_PLUGIN_PATH: error: '" + dir + "/nowhere' is not a folder"));
}

TEST(CliPlugin, EveryKindOfBadPluginExitsTwoWithItsReason) {
  const std::string dir = temporaryDirectory();
  std::ofstream(dir + "/libtext.so") << "not a library";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/libmissing.so", dir + "/libmissing.so: no such file"},
      {dir, dir + ": not a file"},
      {dir + "/libtext.so", dir + "/libtext.so: not a shared library"},
      {testPlugin("mamp_test_no_entry_point"),
       testPlugin("mamp_test_no_entry_point") + ": not a mamp plugin"},
      {testPlugin("mamp_test_api_mismatch"),
       testPlugin("mamp_test_api_mismatch") + ": built for plugin API " +
           std::to_string(MAMP_PLUGIN_API_VERSION + 41) + ", this mamp has " +
           std::to_string(MAMP_PLUGIN_API_VERSION)},
      {testPlugin("mamp_test_duplicate_builtin"), "planner 'rrtconnect' is built in"},
      {testPlugin("mamp_test_register_throws"), "mamp_register_plugin threw"},
      {testPlugin("mamp_test_twin_a") + " --plugin " + testPlugin("mamp_test_twin_b"),
       testPlugin("mamp_test_twin_b") + ": planner 'twin' is already registered by plugin " +
           testPlugin("mamp_test_twin_a")},
  };
  for (const auto& [plugin, reason] : cases) {
    for (const std::string& command : {"planners --plugin " + plugin,
                                       "query " + koga() + " --object OBJ_3 --plugin " + plugin}) {
      const auto r = runMamp(command);
      EXPECT_EQ(r.exitCode, 2) << command << "\n" << r.output;
      EXPECT_THAT(r.output, HasSubstr("--plugin: error: "));
      EXPECT_THAT(r.output, HasSubstr(reason)) << command;
    }
  }
}

TEST(CliPlugin, APlannerThatThrowsIsAnErrorNamingItAndItsPlugin) {
  const std::string plugin = testPlugin("mamp_test_broken");
  for (const char* planner : {"throws_in_solve", "throws_logic_error", "throws_int",
                              "throws_in_factory", "null_factory"}) {
    const auto r =
        runMamp("query " + koga() + " --object OBJ_3 --plugin " + plugin + " --planner " + planner);
    EXPECT_EQ(r.exitCode, 2) << planner << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(plugin + ": error: planner '" + std::string(planner) +
                                    "' (plugin " + plugin + ")"));
  }
}

TEST(CliPlugin, PlanNeverWritesAPathThroughAWall) {
  const std::string dir = temporaryDirectory();
  std::ofstream(dir + "/walls.yaml") << "object_planner: wall_walker\n";
  const auto r = runMamp("plan " + koga() + " --plugin " + testPlugin("mamp_test_broken") +
                         " --config " + dir + "/walls.yaml -o " + dir + "/plan.json");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("planner 'wall_walker' (plugin " + testPlugin("mamp_test_broken") +
                        ") returned a path that mamp rejects: the motion from state 0"));
  EXPECT_FALSE(fs::exists(dir + "/plan.json"));
}

}  // namespace
}  // namespace mamp::test
