// Replaying OMPL.app solution paths in imported scenes (app/import/omplapp_path.h), importing a
// whole folder of problems (omplapp_folder.h) and their command lines, on the hand-made problems
// of tests/data/omplapp; and, when the shared folder ../shared/omplapp-2d is there, OMPL.app's
// own Maze and BugTrap with their own solution paths, which must replay clear.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/omplapp_test_support.h"
#include "import/omplapp_folder.h"
#include "import/omplapp_import.h"
#include "import/omplapp_path.h"
#include "mamp/core/exact_geometry.h"

namespace mamp {
namespace {

namespace fs = std::filesystem;
using import::readOmplAppPath;
using import::replayPath;
using test::expectError;
using test::omplappData;
using test::quoted;
using test::runMamp;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(OmplAppPath, ReadsStatesAndRejectsMalformedLines) {
  const auto states = readOmplAppPath(omplappData("offset_robot.path"));
  ASSERT_EQ(states.size(), 3u);  // the blank line is skipped
  EXPECT_DOUBLE_EQ(states[1].pose.x, 4.55);
  EXPECT_DOUBLE_EQ(states[1].pose.theta, 0.785398);
  EXPECT_EQ(states[2].line, 4);
  const std::string dir = test::temporaryDirectory();
  InputError e =
      expectError([&] { readOmplAppPath(test::writeFile(dir, "a.path", "1 2 3\n1 2\n")); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.problem(), HasSubstr("'x y theta', found 2 value(s)"));
  e = expectError([&] { readOmplAppPath(test::writeFile(dir, "b.path", "1 2 3\n1 two 3\n")); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 3);
  EXPECT_THAT(e.problem(), HasSubstr("'two' is not a finite number"));
  e = expectError([&] { readOmplAppPath(test::writeFile(dir, "c.path", "\n\n")); });
  EXPECT_THAT(e.problem(), HasSubstr("no states"));
  e = expectError([&] { readOmplAppPath(dir + "/none.path"); });
  EXPECT_THAT(e.problem(), HasSubstr("no such file"));
}

TEST(OmplAppPath, ReplayReportsExactlyTheStatesThatCollideOrLeave) {
  const auto imported = import::convertOmplApp(omplappData("offset_robot.cfg"), "offset");
  const auto clear = replayPath(imported.scene, imported.problem.volume,
                                readOmplAppPath(omplappData("offset_robot.path")));
  EXPECT_TRUE(clear.clear());
  EXPECT_EQ(clear.states, 3u);
  // The robot spans 0.667 left of its reference point: 0.833 from the hole's wall at x = 3.
  EXPECT_GT(clear.minClearance, 0.3);
  EXPECT_LT(clear.minClearance, 1.0);

  // State 2 pokes into the square right of the hole, state 3 reaches outside the workspace
  // (12 x 10), state 4's reference point lies outside the volume too.
  const auto replay = replayPath(imported.scene, imported.problem.volume,
                                 readOmplAppPath(omplappData("offset_robot_bad.path")));
  ASSERT_EQ(replay.violations.size(), 3u);
  EXPECT_EQ(replay.violations[0].index, 1u);
  EXPECT_FALSE(replay.violations[0].obstacles.empty());
  EXPECT_FALSE(replay.violations[0].outsideWorkspace);
  EXPECT_EQ(replay.violations[1].index, 2u);
  EXPECT_TRUE(replay.violations[1].obstacles.empty());
  EXPECT_TRUE(replay.violations[1].outsideWorkspace);
  EXPECT_FALSE(replay.violations[1].outsideVolume);
  EXPECT_TRUE(replay.violations[2].outsideVolume);
  EXPECT_THAT(replay.violations[0].describe(), HasSubstr("state 2 (line 2) at [5.6, 5.5, 0]"));
  EXPECT_THAT(replay.summary(), HasSubstr("5 states, 3 not clear (1 collide, 2 leave"));
  // Independently: each reported state overlaps what the test says it does.
  const Polygon placed = transformed(imported.scene.objects[0].polygon, {5.6, 5.5, 0.0});
  EXPECT_TRUE(exact::polygonsIntersect(placed, Polygon{{{6, 4}, {9, 4}, {9, 7}, {6, 7}}}));
}

TEST(CliImportOmplApp, CheckPathExitsWith4OnCollidingStates) {
  auto r = runMamp("import-omplapp " + quoted(omplappData("offset_robot.cfg")) + " --check-path " +
                   quoted(omplappData("offset_robot.path")));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 states, all clear"));
  EXPECT_THAT(r.output, Not(HasSubstr("wrote")));  // no -o: nothing written
  r = runMamp("import-omplapp " + quoted(omplappData("offset_robot.cfg")) + " --check-path " +
              quoted(omplappData("offset_robot_bad.path")));
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("state 2 (line 2) at [5.6, 5.5, 0]: overlaps obstacle_"));
  EXPECT_THAT(r.output, HasSubstr("state 4 (line 4) at [12.5, 5, 0]: reaches outside the "
                                  "workspace; its reference point lies outside"));
  r = runMamp("import-omplapp " + quoted(omplappData("offset_robot.cfg")) + " --check-path " +
              quoted(omplappData("u_world.cfg")));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("u_world.cfg:1:1: error: expected one SE(2) state per line"));
  r = runMamp("import-omplapp " + quoted(omplappData("kinematic_car.cfg")) + " -o " +
              quoted(test::temporaryDirectory() + "/k.yaml"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("kinematic_car.cfg:6:1: error: 'control = kinematic_car' makes "
                                  "this a kinodynamic problem"));
}

/// A folder of problems, good and bad, with the meshes they need.
std::string problemFolder() {
  const std::string dir = test::temporaryDirectory();
  for (const char* file : {"offset_robot.cfg", "offset_robot.obj", "hole_world.obj",
                           "kinematic_car.cfg", "l_robot.obj", "u_world.dae", "u_world.cfg",
                           "missing_start_x.cfg", "broken_mesh.cfg", "broken.dae"})
    fs::copy_file(omplappData(file), dir + "/" + file);
  fs::copy_file(omplappData("offset_robot_bad.path"), dir + "/offset_robot.path");
  test::writeFile(dir, "notes.txt", "not a problem");
  return dir;
}

TEST(OmplAppFolder, ImportsEveryProblemWhateverHappensToTheOthers) {
  const std::string dir = problemFolder();
  const std::string out = test::temporaryDirectory() + "/scenes";
  const auto folder = import::importOmplAppFolder(dir, out);
  ASSERT_EQ(folder.rows.size(), 5u);  // every .cfg, in name order
  using Status = import::FolderRow::Status;
  const auto& broken = folder.rows[0];
  EXPECT_EQ(broken.problem, "broken_mesh.cfg");
  EXPECT_EQ(broken.status, Status::Failed);
  EXPECT_THAT(broken.reason, HasSubstr("cannot read mesh"));
  EXPECT_EQ(folder.rows[1].problem, "kinematic_car.cfg");
  EXPECT_EQ(folder.rows[1].status, Status::Skipped);
  EXPECT_EQ(folder.rows[1].robot, "l_robot.obj");
  EXPECT_THAT(folder.rows[1].reason, HasSubstr("kinodynamic"));
  EXPECT_EQ(folder.rows[2].status, Status::Failed);  // missing_start_x
  const auto& offset = folder.rows[3];
  EXPECT_EQ(offset.status, Status::Imported);
  EXPECT_TRUE(offset.hasPath);
  EXPECT_FALSE(offset.pathClear);
  EXPECT_THAT(offset.replay, HasSubstr("5 states, 3 not clear"));
  EXPECT_TRUE(fs::exists(out + "/offset_robot.yaml"));
  EXPECT_EQ(folder.rows[4].status, Status::Imported);  // u_world, no .path
  EXPECT_FALSE(folder.rows[4].hasPath);
  EXPECT_TRUE(fs::exists(out + "/u_world.yaml"));
  EXPECT_EQ(folder.exitCode(), 2);
  const std::string table = folder.table();
  EXPECT_THAT(table, HasSubstr("| problem | robot | status | reason | replay |"));
  EXPECT_THAT(table, HasSubstr("| u_world.cfg | l_robot.obj | imported |  | no .path |"));
}

TEST(CliImportOmplApp, FolderPrintsTheTableAndTheWorstExitCode) {
  const std::string dir = problemFolder();
  const std::string out = test::temporaryDirectory() + "/scenes";
  auto r = runMamp("import-omplapp " + quoted(dir) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("| offset_robot.cfg | offset_robot.obj | imported |"));
  EXPECT_THAT(r.output, HasSubstr("missing_start_x.cfg:2:1: error: missing key 'start.x'"));
  // Without the broken problems, the colliding replay decides: exit 4.
  for (const char* bad : {"broken_mesh.cfg", "missing_start_x.cfg"}) fs::remove(dir + "/" + bad);
  r = runMamp("import-omplapp " + quoted(dir) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 4) << r.output;
  fs::copy_file(omplappData("offset_robot.path"), dir + "/offset_robot.path",
                fs::copy_options::overwrite_existing);
  r = runMamp("import-omplapp " + quoted(dir) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("| kinematic_car.cfg | l_robot.obj | skipped |"));
  r = runMamp("import-omplapp " + quoted(dir));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("give the folder to write the scenes to"));
}

// OMPL.app's own problems and solution paths, when the shared folder is there (they may not be
// redistributed, so a fresh clone skips this test).
TEST(OmplAppShared, MazeAndBugTrapSolutionPathsReplayClear) {
  const std::string shared = test::sharedOmplAppFolder();
  if (shared.empty()) GTEST_SKIP() << "../shared/omplapp-2d is not there";
  for (const char* problem : {"Maze_planar", "BugTrap_planar"}) {
    SCOPED_TRACE(problem);
    const auto imported =
        import::convertOmplApp(shared + "/" + problem + ".cfg", std::string(problem) + ".yaml");
    const auto replay = replayPath(imported.scene, imported.problem.volume,
                                   readOmplAppPath(shared + "/" + problem + ".path"));
    EXPECT_GT(replay.states, 50u);
    EXPECT_TRUE(replay.clear()) << replay.violations.front().describe();
    // Clear by far more than the projection can move a boundary (half a grid step).
    EXPECT_GT(replay.minClearance, 10 * imported.worldGridStep);
  }
  const std::string out = test::temporaryDirectory();
  const auto r = runMamp("import-omplapp " + quoted(shared) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  for (const char* row : {"| Maze_planar.cfg | car2_planar_robot.dae | imported |  | ",
                          "| BugTrap_planar.cfg | car1_planar_robot.dae | imported |  | "})
    EXPECT_THAT(r.output, HasSubstr(row));
  EXPECT_THAT(r.output, Not(HasSubstr("not clear")));
}

}  // namespace
}  // namespace mamp
