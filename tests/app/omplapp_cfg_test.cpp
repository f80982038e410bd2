// The OMPL.app cfg reader (app/import/cfg_file.h, omplapp_cfg.h) on cfg files made for these
// tests: every key OMPL.app's planar cfgs use, [planner] lists with repeated names as OMPL.app's
// benchmark program groups them, kinodynamic and 3-D problems refused, unknown sections and keys
// warned about, bad values at their line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/omplapp_test_support.h"
#include "import/cfg_file.h"
#include "import/omplapp_cfg.h"

namespace mamp {
namespace {

using import::readOmplAppConfig;
using test::expectError;
using test::omplappData;
using ::testing::HasSubstr;

const std::string kPlanarProblem =
    "[problem]\nrobot = r.obj\nworld = w.obj\nstart.x = 1\nstart.y = 0\nstart.theta = 0\n"
    "goal.x = 1\ngoal.y = 1\ngoal.theta = 0\nvolume.min.x = 0\nvolume.min.y = 0\n"
    "volume.max.x = 5\nvolume.max.y = 5\n";  // 13 lines

bool hasWarning(const import::OmplAppProblem& p, int line, const std::string& text) {
  for (const auto& w : p.warnings)
    if (w.line == line && w.text.find(text) != std::string::npos) return true;
  return false;
}

TEST(CfgFile, KeepsRepeatedKeysInOrderWithTheirLines) {
  const std::string dir = test::temporaryDirectory();
  const auto file = import::readCfgFile(test::writeFile(
      dir, "a.cfg", "# comment\n[planner]\nrrt=\n  rrt = # a comment after the value\nx=a=b\n"));
  ASSERT_EQ(file.entries.size(), 3u);
  EXPECT_EQ(file.entries[0].key, "rrt");
  EXPECT_EQ(file.entries[0].line, 3);
  EXPECT_EQ(file.entries[1].value, "");
  EXPECT_EQ(file.entries[1].line, 4);
  EXPECT_EQ(file.entries[2].value, "a=b");  // the first '=' splits
  EXPECT_EQ(file.entries[2].section, "planner");
  const InputError e = expectError(
      [&] { import::readCfgFile(test::writeFile(dir, "b.cfg", "[problem]\nrobot r.obj\n")); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.problem(), HasSubstr("expected key = value"));
  EXPECT_THAT(expectError([&] {
                import::readCfgFile(test::writeFile(dir, "c.cfg", "[problem\n"));
              }).problem(),
              HasSubstr("malformed section header"));
}

TEST(OmplAppConfig, ReadsTheProblemAndTheBenchmark) {
  const auto problem = readOmplAppConfig(omplappData("u_world.cfg"));
  EXPECT_EQ(problem.name, "UWorld");
  EXPECT_EQ(std::filesystem::path(problem.robotMesh),
            std::filesystem::path(omplappData("l_robot.obj")));
  EXPECT_EQ(std::filesystem::path(problem.worldMesh),
            std::filesystem::path(omplappData("u_world.dae")));
  EXPECT_DOUBLE_EQ(problem.start.x, 5.0);
  EXPECT_DOUBLE_EQ(problem.start.y, 4.0);
  EXPECT_DOUBLE_EQ(problem.goal.x, 5.0);
  EXPECT_DOUBLE_EQ(problem.goal.y, 1.0);
  EXPECT_DOUBLE_EQ(problem.volume.min.x(), 0.0);
  EXPECT_DOUBLE_EQ(problem.volume.max.y(), 10.0);
  EXPECT_DOUBLE_EQ(*problem.timeLimit, 10.0);
  EXPECT_DOUBLE_EQ(*problem.memoryLimit, 1000.0);
  EXPECT_EQ(*problem.runCount, 3);
  EXPECT_EQ(problem.benchmarkLine, 17);
  EXPECT_DOUBLE_EQ(problem.goalThreshold, 1e-6);  // OMPL.app's default
  EXPECT_TRUE(problem.objective.empty());
  ASSERT_EQ(problem.planners.size(), 2u);
  EXPECT_EQ(problem.planners[0].type, "rrt");
  EXPECT_EQ(problem.planners[1].type, "kpiece");
  EXPECT_TRUE(problem.warnings.empty());
}

TEST(OmplAppConfig, EveryKeyOfThePlanarCfgsAndRepeatedPlanners) {
  const std::string cfg = omplappData("full_format.cfg");
  const auto p = readOmplAppConfig(cfg);
  EXPECT_EQ(p.name, "full_format");  // no name: the cfg's stem
  EXPECT_EQ(p.objective, "length");
  ASSERT_TRUE(p.objectiveThreshold.has_value());
  EXPECT_DOUBLE_EQ(*p.objectiveThreshold, 0.0);
  EXPECT_DOUBLE_EQ(p.goalThreshold, 1e-4);
  EXPECT_DOUBLE_EQ(*p.timeLimit, 300.0);
  EXPECT_DOUBLE_EQ(*p.memoryLimit, 8000.0);
  EXPECT_EQ(*p.runCount, 50);

  // Instances in file order; `name.name` labels, `name.param` sets the latest instance's.
  ASSERT_EQ(p.planners.size(), 9u);
  const std::vector<std::string> types{"prm",     "rrtstar", "lbtrrt",    "aps", "aps",
                                       "rrtstar", "kpiece",  "sycloprrt", "foo"};
  for (std::size_t i = 0; i < types.size(); ++i) EXPECT_EQ(p.planners[i].type, types[i]) << i;
  EXPECT_EQ(p.planners[1].label, "RRT*");
  EXPECT_EQ(p.planners[3].label, "APS1");
  ASSERT_EQ(p.planners[3].params.size(), 1u);
  EXPECT_EQ(p.planners[3].params[0].key, "num_planners");
  EXPECT_EQ(p.planners[3].params[0].value, "1");
  EXPECT_EQ(p.planners[4].label, "APS4");
  EXPECT_EQ(p.planners[4].params[0].value, "4");
  EXPECT_EQ(p.planners[5].label, "RRT*prune");
  EXPECT_EQ(p.planners[5].params[0].key, "prune");
  EXPECT_EQ(p.planners[6].type, "kpiece");  // OMPL.app lower-cases planner keys
  EXPECT_EQ(p.planners[6].params[0].key, "range");
  EXPECT_EQ(p.planners[6].params[0].value, "2.5");
  EXPECT_TRUE(p.planners[7].knownToOmplApp);  // sycloprrt: a control planner, but known
  EXPECT_FALSE(p.planners[8].knownToOmplApp);

  // Unknown sections and keys are warned about, at their lines, and skipped.
  EXPECT_TRUE(hasWarning(p, 28, "unknown section [display] skipped"));
  EXPECT_TRUE(hasWarning(p, 20, "'longest_valid_segment_fraction' skipped"));
  EXPECT_TRUE(hasWarning(p, 26, "save_paths skipped"));
  EXPECT_EQ(p.warnings.size(), 3u);
}

TEST(OmplAppConfig, KinodynamicAnd3dProblemsAreRefusedWithTheReason) {
  const std::string cfg = omplappData("kinematic_car.cfg");
  const auto e = expectError<import::NotPlanarProblem>([&] { readOmplAppConfig(cfg); });
  EXPECT_EQ(e.file(), cfg);
  EXPECT_EQ(e.line(), 6);
  EXPECT_THAT(e.problem(), HasSubstr("'control = kinematic_car' makes this a kinodynamic"));
  EXPECT_THAT(e.problem(), HasSubstr("cannot slide sideways"));

  const std::string dir = test::temporaryDirectory();
  for (const char* key : {"start.z = 2\n", "goal.axis.x = 1\n"}) {
    const auto spatial = expectError<import::NotPlanarProblem>(
        [&] { readOmplAppConfig(test::writeFile(dir, "3d.cfg", kPlanarProblem + key)); });
    EXPECT_EQ(spatial.line(), 14);
    EXPECT_THAT(spatial.problem(), HasSubstr("3-D"));
  }
}

TEST(OmplAppConfig, MissingKeyNamesTheFileTheSectionAndTheKey) {
  const std::string cfg = omplappData("missing_start_x.cfg");
  const InputError e = expectError([&] { readOmplAppConfig(cfg); });
  EXPECT_EQ(e.file(), cfg);
  EXPECT_EQ(e.line(), 2);  // the [problem] header
  EXPECT_THAT(e.problem(), HasSubstr("missing key 'start.x' in [problem]"));
}

TEST(OmplAppConfig, MissingFileIsAnInputError) {
  const std::string cfg = test::temporaryDirectory() + "/none.cfg";
  const InputError e = expectError([&] { readOmplAppConfig(cfg); });
  EXPECT_EQ(e.file(), cfg);
  EXPECT_THAT(e.problem(), HasSubstr("no such file"));
}

TEST(OmplAppConfig, BadValuesAndRepeatedProblemKeysAreRejectedAtTheirLine) {
  const std::string dir = test::temporaryDirectory();
  const auto fails = [&](const std::string& extra) {
    return expectError(
        [&] { readOmplAppConfig(test::writeFile(dir, "bad.cfg", kPlanarProblem + extra)); });
  };
  InputError e = fails("threshold = nan\n");
  EXPECT_EQ(e.line(), 14);
  EXPECT_THAT(e.problem(), HasSubstr("expected a finite number"));
  e = fails("start.x = 2\n");  // boost::program_options, and so OMPL.app, refuse it too
  EXPECT_EQ(e.line(), 14);
  EXPECT_THAT(e.problem(),
              HasSubstr("repeated key 'start.x' in [problem] (first given on line 4)"));
  e = fails("objective = speed\n");
  EXPECT_THAT(e.problem(), HasSubstr("unknown objective 'speed'"));
  e = fails("[benchmark]\nrun_count = 2.5\n");
  EXPECT_EQ(e.line(), 15);
  EXPECT_THAT(e.problem(), HasSubstr("whole number"));
  e = fails("[benchmark]\ntime_limit = -1\n");
  EXPECT_THAT(e.problem(), HasSubstr("time_limit must be positive"));
  e = fails("[benchmark]\nmem_limit = 1\nmem_limit = 2\n");
  EXPECT_EQ(e.line(), 16);

  // Without [benchmark] there are no limits, and the name defaults to the stem.
  const auto plain = readOmplAppConfig(test::writeFile(dir, "plain.cfg", kPlanarProblem));
  EXPECT_FALSE(plain.timeLimit || plain.memoryLimit || plain.runCount);
  EXPECT_EQ(plain.benchmarkLine, 0);
  EXPECT_EQ(plain.name, "plain");
  EXPECT_TRUE(plain.planners.empty());
}

}  // namespace
}  // namespace mamp
