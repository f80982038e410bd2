// Text that is not UTF-8, in every kind of file mamp reads, is refused when the file is read:
// exit 2 with the file, line and column, never a plan that then fails to be written (exit 70).
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace mamp {
namespace {

using test::runMamp;
using ::testing::HasSubstr;
using ::testing::Not;

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `source` with its first `from` replaced by `to`, written to `folder/name`.
std::string corrupted(const std::string& source, const std::string& from, const std::string& to,
                      const std::string& folder, const std::string& name) {
  std::string text = readFile(source);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << source;
  text.replace(at, from.size(), to);
  const std::string path = folder + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void expectRefusedAt(const test::CommandResult& result, const std::string& place) {
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr(place + ": error: not UTF-8 text: byte 0xFF never occurs"))
      << result.output;
}

TEST(CliUtf8, AnObjectNameInASceneIsRefusedAtLoad) {
  const std::string dir = test::temporaryDirectory();
  // `  - name: BLOCK` is line 14; the bad byte is the 13th character.
  const std::string scene = corrupted(test::sourcePath("scenes/one_arm.yaml"), "name: BLOCK",
                                      "name: BL\xFFOCK", dir, "scene.yaml");
  expectRefusedAt(runMamp("check " + quoted(scene)), scene + ":14:13");
  const auto plan = runMamp("plan " + quoted(scene) + " -o " + quoted(dir + "/plan.json"));
  expectRefusedAt(plan, scene + ":14:13");
  EXPECT_THAT(plan.output, Not(HasSubstr("invalid UTF-8 byte")));
}

// A fuzzing find: raw control bytes in a plain scalar pass the file's byte check, yet the name
// the YAML reader makes of them is not UTF-8. It is refused at its place.
TEST(CliUtf8, ANameThatIsNotUtf8OnceReadIsRefusedAtItsPlace) {
  const std::string dir = test::temporaryDirectory();
  const std::string scene = corrupted(test::sourcePath("scenes/one_arm.yaml"), "name: BLOCK",
                                      std::string("name: BL\x01\x00_OCK", 14), dir, "scene.yaml");
  for (const std::string command : {"check ", "plan "}) {
    const auto result = runMamp(command + quoted(scene) +
                                (command == "plan " ? " -o " + quoted(dir + "/p.json") : ""));
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_THAT(result.output, HasSubstr(scene + ":14:"));
    EXPECT_THAT(result.output, HasSubstr("is not UTF-8 text once read"));
  }
}

TEST(CliUtf8, AConfigurationFileIsRefused) {
  const std::string dir = test::temporaryDirectory();
  const std::string config = dir + "/config.yaml";
  std::ofstream(config, std::ios::binary) << "object_planner: pf\n# caf\xFF\ntime_limit: 2\n";
  expectRefusedAt(runMamp("plan " + quoted(test::sourcePath("scenes/one_arm.yaml")) + " --config " +
                          quoted(config)),
                  config + ":2:6");
}

TEST(CliUtf8, APlanFileIsRefused) {
  const std::string dir = test::temporaryDirectory();
  const std::string scene = test::sourcePath("scenes/one_arm.yaml");
  const auto planned = runMamp("plan " + quoted(scene) + " -o " + quoted(dir + "/plan.json"));
  ASSERT_EQ(planned.exitCode, 0) << planned.output;
  const std::string plan = corrupted(dir + "/plan.json", "\"scene\": \"one_arm\"",
                                     "\"scene\": \"one_\xFF\"", dir, "bad.json");
  // The scene name is on line 3 of the plan file, after `  "scene": "one_`.
  expectRefusedAt(runMamp("validate " + quoted(scene) + " " + quoted(plan)), plan + ":3:17");
}

TEST(CliUtf8, ABenchmarkSuiteIsRefused) {
  const std::string dir = test::temporaryDirectory();
  const std::string suite = corrupted(test::sourcePath("tests/data/bench/tiny_suite.yaml"),
                                      "name: tiny", "name: t\xFFny", dir, "suite.yaml");
  expectRefusedAt(runMamp("bench " + quoted(suite) + " -o " + quoted(dir + "/out")),
                  suite + ":2:8");
}

TEST(CliUtf8, ABenchmarkShardsResultFileIsRefusedWhenMerged) {
  const std::string dir = test::temporaryDirectory();
  std::ofstream(dir + "/results-part-1-of-1.json", std::ios::binary)
      << "{\n \"name\": \"t\xFF\"\n}\n";
  expectRefusedAt(runMamp("bench " + quoted(test::sourcePath("tests/data/bench/tiny_suite.yaml")) +
                          " -o " + quoted(dir) + " --merge"),
                  dir + "/results-part-1-of-1.json:2:12");
}

TEST(CliUtf8, AnOmplAppProblemAndPathFileAreRefused) {
  const std::string dir = test::temporaryDirectory();
  const std::string data = test::sourcePath("tests/data/omplapp/");
  // The meshes next to the .cfg are found relative to it: copy them along.
  for (const char* mesh : {"offset_robot.obj", "hole_world.obj"})
    std::ofstream(dir + "/" + mesh, std::ios::binary) << readFile(data + mesh);
  const std::string cfg = corrupted(data + "offset_robot.cfg", "name = OffsetRobot",
                                    "name = Offset\xFFRobot", dir, "problem.cfg");
  expectRefusedAt(runMamp("import-omplapp " + quoted(cfg) + " -o " + quoted(dir + "/s.yaml")),
                  cfg + ":5:14");
  const std::string path =
      corrupted(data + "offset_robot.path", "4.55 5.45", "4.55\xFF 5.45", dir, "bad.path");
  expectRefusedAt(runMamp("import-omplapp " + quoted(data + "offset_robot.cfg") + " --check-path " +
                          quoted(path)),
                  path + ":2:5");
}

}  // namespace
}  // namespace mamp
