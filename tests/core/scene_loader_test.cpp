// The scene loader: valid scenes load with the values of the file, and every kind of bad input is
// an InputError that names the file, the line and column of the offending node, what is wrong and
// what was expected.
#include "mamp/core/scene_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "mamp/core/polygon.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr const char* kFile = "scene.yaml";

// A small valid scene. Every value is spelled differently so that each edit below finds exactly
// one place to change.
const std::string kBase = R"(name: mini
workspace: {min: [0, 0], max: [10, 10]}
obstacles:
  - name: wall
    polygon: [[4, 0], [5, 0], [5, 3], [4, 3]]
arms:
  - name: left
    base: [1, 1]
    links: [3, 3]
    link_width: 0.2
    rest: [1.5708, 0, 0]
  - name: right
    base: [9, 1]
    links: [3.5, 2.5]
    link_width: 0.3
    rest: [1.5, 0.1, 0]
objects:
  - name: box
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 5, 0]
    goal: [8, 5, 0]
  - name: bar
    polygon: [[-1, -0.25], [1, -0.25], [1, 0.25], [-1, 0.25]]
    arms_required: 2
    grasps: [[-0.75, 0], [0.75, 0]]
    initial: [5, 7, 0]
)";

/// `text` with the single occurrence of `from` replaced by `to`.
std::string edit(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' does not occur exactly once in the scene text";
    return text;
  }
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

std::string edit(std::string text,
                 std::initializer_list<std::pair<std::string, std::string>> edits) {
  for (const auto& [from, to] : edits) text = edit(text, from, to);
  return text;
}

struct Position {
  int line = 0;
  int column = 0;
};

/// 1-based line and column where the single occurrence of `needle` starts in `text`.
Position positionOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos || text.find(needle, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << needle << "' does not occur exactly once in the scene text";
    return {};
  }
  Position p{1, 1};
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

/// The InputError that parsing `yaml` throws; a test failure when it loads.
InputError errorOf(const std::string& yaml) {
  try {
    parseScene(yaml, kFile);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "the scene loaded, but an InputError was expected:\n" << yaml;
  return InputError("", -1, -1, "(no error)");
}

/// Parsing `yaml` fails at the start of `needle` with a message containing every keyword.
void expectErrorAt(const std::string& yaml, const std::string& needle,
                   std::initializer_list<std::string> keywords) {
  const InputError e = errorOf(yaml);
  const Position p = positionOf(yaml, needle);
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), p.line) << "error: " << e.what() << "\nexpected at '" << needle << "'";
  EXPECT_EQ(e.column(), p.column) << "error: " << e.what() << "\nexpected at '" << needle << "'";
  EXPECT_THAT(std::string(e.what()), StartsWith(std::string(kFile) + ":" + std::to_string(p.line) +
                                                ":" + std::to_string(p.column) + ": error: "));
  for (const auto& keyword : keywords) EXPECT_THAT(e.problem(), HasSubstr(keyword));
}

// ---------------------------------------------------------------------------------------------
// Valid scenes.

TEST(SceneLoader, BaseSceneLoadsWithItsValues) {
  const Scene scene = parseScene(kBase, kFile);
  EXPECT_EQ(scene.name, "mini");
  EXPECT_EQ(scene.sourceFile, kFile);
  EXPECT_EQ(scene.workspace.min, Vec2(0, 0));
  EXPECT_EQ(scene.workspace.max, Vec2(10, 10));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_EQ(scene.obstacles[0].name, "wall");
  EXPECT_EQ(scene.obstacles[0].polygon.size(), 4u);
  ASSERT_EQ(scene.arms.size(), 2u);
  EXPECT_EQ(scene.arms[1].name, "right");
  EXPECT_EQ(scene.arms[1].base, Vec2(9, 1));
  EXPECT_DOUBLE_EQ(scene.arms[1].link1, 3.5);
  EXPECT_DOUBLE_EQ(scene.arms[1].link2, 2.5);
  EXPECT_DOUBLE_EQ(scene.arms[1].linkWidth, 0.3);
  EXPECT_DOUBLE_EQ(scene.arms[1].rest[0], 1.5);
  EXPECT_DOUBLE_EQ(scene.arms[1].rest[1], 0.1);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].armsRequired, 1);
  ASSERT_TRUE(scene.objects[0].goal.has_value());
  EXPECT_DOUBLE_EQ(scene.objects[0].goal->x, 8);
  EXPECT_EQ(scene.objects[1].armsRequired, 2);
  EXPECT_EQ(scene.objects[1].grasps.size(), 2u);
  EXPECT_FALSE(scene.planning.node.IsDefined() && !scene.planning.node.IsNull());
}

TEST(SceneLoader, Koga1992LoadsWithTheExpectedContents) {
  const std::string path = test::sourcePath("scenes/koga1992.yaml");
  const Scene scene = loadScene(path);
  EXPECT_EQ(scene.name, "koga1992");
  EXPECT_EQ(scene.sourceFile, path);
  EXPECT_EQ(scene.workspace.min, Vec2(0, 0));
  EXPECT_EQ(scene.workspace.max, Vec2(20, 14));
  ASSERT_EQ(scene.obstacles.size(), 5u);
  EXPECT_EQ(scene.obstacles[0].name, "corridor_floor");
  EXPECT_EQ(scene.obstacles[3].polygon.size(), 5u);  // block_a
  EXPECT_EQ(scene.obstacles[4].polygon.size(), 6u);  // block_b
  ASSERT_EQ(scene.arms.size(), 2u);
  EXPECT_EQ(scene.arms[0].name, "ARM_1");
  EXPECT_EQ(scene.arms[0].base, Vec2(1, 1));
  EXPECT_EQ(scene.arms[1].base, Vec2(19, 13));
  for (const Arm& arm : scene.arms) {
    EXPECT_DOUBLE_EQ(arm.link1, 8.5);
    EXPECT_DOUBLE_EQ(arm.link2, 8.5);
    EXPECT_DOUBLE_EQ(arm.linkWidth, 0.4);
    EXPECT_DOUBLE_EQ(arm.rest[1], -2.9916);
  }
  EXPECT_DOUBLE_EQ(scene.arms[0].rest[0], 1.5708);
  EXPECT_DOUBLE_EQ(scene.arms[1].rest[0], -1.5708);
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objectIndex("OBJ_2"), 1);
  const MovableObject& obj2 = scene.objects[1];
  EXPECT_EQ(obj2.armsRequired, 2);
  ASSERT_EQ(obj2.grasps.size(), 2u);
  EXPECT_EQ(obj2.grasps[0], Vec2(-2.1, 0));
  EXPECT_DOUBLE_EQ(obj2.initial.x, 3.5);
  EXPECT_DOUBLE_EQ(obj2.initial.y, 7.5);
  ASSERT_TRUE(obj2.goal.has_value());
  EXPECT_DOUBLE_EQ(obj2.goal->theta, 3.14159265);
  EXPECT_EQ(scene.objects[0].armsRequired, 1);
  EXPECT_EQ(scene.objects[2].polygon.size(), 8u);
  for (const auto& object : scene.objects) EXPECT_TRUE(object.goal.has_value()) << object.name;
  EXPECT_TRUE(scene.planning.node.IsMap());
  EXPECT_EQ(scene.planning.sourceFile, path);
}

TEST(SceneLoader, GoalIsOptional) {
  const Scene scene = parseScene(kBase, kFile);
  EXPECT_FALSE(scene.objects[1].goal.has_value());  // 'bar' has no goal key
  const Scene nullGoal = parseScene(edit(kBase, "goal: [8, 5, 0]", "goal: ~"), kFile);
  EXPECT_FALSE(nullGoal.objects[0].goal.has_value());
}

TEST(SceneLoader, BothPolygonOrientationsAreAccepted) {
  const std::string clockwise =
      edit(kBase, {{"[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [4, 3], [5, 3], [5, 0]]"},
                   {"[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]",
                    "[[-0.5, -0.5], [-0.5, 0.5], [0.5, 0.5], [0.5, -0.5]]"}});
  const Scene ccw = parseScene(kBase, kFile);
  const Scene cw = parseScene(clockwise, kFile);
  EXPECT_GT(signedArea(ccw.obstacles[0].polygon), 0.0);
  EXPECT_DOUBLE_EQ(std::abs(signedArea(cw.obstacles[0].polygon)), 3.0);
  EXPECT_DOUBLE_EQ(std::abs(signedArea(cw.objects[0].polygon)), 1.0);
  // The grasp point inside the clockwise object is still found inside it.
  EXPECT_EQ(cw.objects[0].grasps.size(), 1u);
}

TEST(SceneLoader, NonConvexPolygonIsAccepted) {
  const Scene scene = parseScene(
      edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [6, 0], [6, 3], [5, 1], [4, 3]]"),
      kFile);
  EXPECT_EQ(scene.obstacles[0].polygon.size(), 5u);
}

TEST(SceneLoader, ObstaclesArmsAndPlanningAreOptional) {
  const std::string yaml = R"(name: bare
workspace: {min: [0, 0], max: [4, 4]}
objects:
  - name: puck
    polygon: [[0, 0], [1, 0], [0, 1]]
    arms_required: 1
    grasps: []
    initial: [1, 1, 0]
)";
  const Scene scene = parseScene(yaml, kFile);
  EXPECT_TRUE(scene.obstacles.empty());
  EXPECT_TRUE(scene.arms.empty());
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(scene.objects[0].grasps.empty());
}

TEST(SceneLoader, WithoutArmsArmsRequiredIsNotCheckedAgainstTheArmCount) {
  // A pure object-path problem: a two-arm object in a scene without arms still loads.
  const std::string yaml = R"(name: paths
workspace: {min: [0, 0], max: [10, 10]}
objects:
  - name: bar
    polygon: [[-1, -0.25], [1, -0.25], [1, 0.25], [-1, 0.25]]
    arms_required: 2
    grasps: [[-0.75, 0], [0.75, 0]]
    initial: [5, 7, 0]
    goal: [5, 3, 1.57]
)";
  const Scene scene = parseScene(yaml, kFile);
  EXPECT_TRUE(scene.arms.empty());
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].armsRequired, 2);
}

TEST(SceneLoader, ObjectTouchingTheWorkspaceBoundaryIsInside) {
  const Scene scene =
      parseScene(edit(kBase, "initial: [2, 5, 0]", "initial: [0.5, 9.5, 0]"), kFile);
  EXPECT_DOUBLE_EQ(scene.objects[0].initial.x, 0.5);
}

// ---------------------------------------------------------------------------------------------
// Malformed YAML and files.

TEST(SceneLoaderErrors, MalformedYamlReportsTheSyntaxErrorPosition) {
  const InputError e = errorOf("name: mini: extra\nworkspace: {min: [0, 0], max: [1, 1]}\n");
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 11);  // the second ':'
  EXPECT_THAT(e.problem(), HasSubstr("malformed YAML"));
  EXPECT_THAT(std::string(e.what()), StartsWith("scene.yaml:1:11: error: malformed YAML"));
}

TEST(SceneLoaderErrors, UnclosedFlowSequenceIsASyntaxError) {
  const std::string yaml = edit(kBase, "base: [9, 1]", "base: [9, 1");
  const InputError e = errorOf(yaml);
  EXPECT_THAT(e.problem(), HasSubstr("malformed YAML"));
  EXPECT_GE(e.line(), positionOf(yaml, "base: [9, 1").line);
  EXPECT_GT(e.column(), 0);
}

TEST(SceneLoaderErrors, TabIndentationIsASyntaxError) {
  const InputError e = errorOf("name: mini\n\tworkspace: {min: [0, 0], max: [1, 1]}\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 1);
  EXPECT_THAT(e.problem(), HasSubstr("tab"));
}

TEST(SceneLoaderErrors, DocumentThatIsNotAMapping) {
  const InputError e = errorOf("- name: mini\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 1);
  EXPECT_THAT(e.problem(), HasSubstr("the scene must be a mapping, found a list"));
}

TEST(SceneLoaderErrors, EmptyDocument) {
  const InputError e = errorOf("");
  EXPECT_EQ(e.file(), kFile);
  EXPECT_THAT(e.problem(), HasSubstr("must be a mapping"));
}

TEST(SceneLoaderErrors, MissingFileIsAnInputErrorNamingIt) {
  const std::string path = test::temporaryDirectory() + "/does-not-exist.yaml";
  try {
    loadScene(path);
    FAIL() << "loading a missing file succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(std::string(e.what()), StartsWith(path + ": error: "));
    EXPECT_THAT(e.problem(), HasSubstr("no such file"));
  }
}

TEST(SceneLoaderErrors, DirectoryIsNotASceneFile) {
  const std::string path = test::temporaryDirectory();
  try {
    loadScene(path);
    FAIL() << "loading a directory succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.problem(), HasSubstr("directory"));
  }
}

TEST(SceneLoaderErrors, FileErrorsNameTheFileAndPosition) {
  const std::string path = test::temporaryDirectory() + "/typo.yaml";
  const std::string yaml = edit(kBase, "    grasps: [[0, 0]]", "    grasp: [[0, 0]]");
  std::ofstream(path) << yaml;
  try {
    loadScene(path);
    FAIL() << "a scene with an unknown key loaded";
  } catch (const InputError& e) {
    const Position p = positionOf(yaml, "grasp: [[0, 0]]");
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), p.line);
    EXPECT_EQ(e.column(), p.column);
    EXPECT_THAT(std::string(e.what()), StartsWith(path + ":" + std::to_string(p.line) + ":" +
                                                  std::to_string(p.column) + ": error: "));
    EXPECT_THAT(e.problem(), HasSubstr("did you mean 'grasps'"));
  }
}

// ---------------------------------------------------------------------------------------------
// Missing required keys: reported at the mapping that lacks them.

TEST(SceneLoaderErrors, MissingTopLevelKeys) {
  expectErrorAt(edit(kBase, "name: mini\n", ""), "workspace:", {"missing key 'name'", "scene"});
  expectErrorAt(edit(kBase, "workspace: {min: [0, 0], max: [10, 10]}\n", ""), "name: mini",
                {"missing key 'workspace'"});
  const auto objects = kBase.find("objects:");
  expectErrorAt(kBase.substr(0, objects), "name: mini", {"missing key 'objects'"});
}

TEST(SceneLoaderErrors, MissingWorkspaceCorner) {
  expectErrorAt(edit(kBase, "{min: [0, 0], max: [10, 10]}", "{min: [0, 0]}"), "{min: [0, 0]}",
                {"missing key 'max'", "workspace"});
}

TEST(SceneLoaderErrors, MissingArmKeys) {
  for (const std::string line : {"    base: [9, 1]\n", "    links: [3.5, 2.5]\n",
                                 "    link_width: 0.3\n", "    rest: [1.5, 0.1, 0]\n"}) {
    SCOPED_TRACE(line);
    const std::string key = line.substr(4, line.find(':') - 4);
    expectErrorAt(edit(kBase, line, ""), "name: right", {"missing key '" + key + "'", "'right'"});
  }
}

TEST(SceneLoaderErrors, MissingArmName) {
  // The arm mapping then starts at 'base'.
  const std::string yaml = edit(kBase, "  - name: left\n    base: [1, 1]", "  - base: [1, 1]");
  expectErrorAt(yaml, "base: [1, 1]", {"missing key 'name'", "an arm"});
}

TEST(SceneLoaderErrors, MissingObjectKeys) {
  for (const std::string line :
       {"    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]\n",
        "    arms_required: 1\n", "    grasps: [[0, 0]]\n", "    initial: [2, 5, 0]\n"}) {
    SCOPED_TRACE(line);
    const std::string key = line.substr(4, line.find(':') - 4);
    expectErrorAt(edit(kBase, line, ""), "name: box", {"missing key '" + key + "'", "'box'"});
  }
}

TEST(SceneLoaderErrors, MissingObstacleKeys) {
  expectErrorAt(edit(kBase, "    polygon: [[4, 0], [5, 0], [5, 3], [4, 3]]\n", ""), "name: wall",
                {"missing key 'polygon'", "'wall'"});
  expectErrorAt(edit(kBase, "  - name: wall\n    polygon:", "  - polygon:"), "polygon: [[4, 0]",
                {"missing key 'name'", "obstacle"});
}

// ---------------------------------------------------------------------------------------------
// Unknown keys: reported at the key, with the nearest valid key or the list of valid keys.

TEST(SceneLoaderErrors, UnknownKeySuggestsTheNearestValidKey) {
  expectErrorAt(edit(kBase, "    polygon: [[-0.5", "    polgon: [[-0.5"), "polgon",
                {"unknown key 'polgon'", "did you mean 'polygon'"});
  expectErrorAt(edit(kBase, "    arms_required: 2", "    arm_required: 2"), "arm_required",
                {"unknown key 'arm_required'", "did you mean 'arms_required'"});
  expectErrorAt(edit(kBase, "    link_width: 0.2", "    linkwidth: 0.2"), "linkwidth",
                {"did you mean 'link_width'"});
  expectErrorAt(edit(kBase, "obstacles:", "obstacle:"),
                "obstacle:", {"unknown key 'obstacle'", "did you mean 'obstacles'"});
  expectErrorAt(edit(kBase, "max: [10, 10]", "mux: [10, 10]"), "mux",
                {"unknown key 'mux'", "did you mean 'max'"});
}

TEST(SceneLoaderErrors, UnknownKeyWithNothingCloseListsTheValidKeys) {
  const std::string yaml =
      edit(kBase, "    initial: [2, 5, 0]\n", "    initial: [2, 5, 0]\n    colour: red\n");
  expectErrorAt(yaml, "colour",
                {"unknown key 'colour'", "valid keys", "name", "polygon", "arms_required", "grasps",
                 "initial", "goal"});
  EXPECT_THAT(errorOf(yaml).problem(), ::testing::Not(HasSubstr("did you mean")));
  expectErrorAt(edit(kBase, "name: mini\n", "name: mini\nvelocity: 3\n"), "velocity",
                {"unknown key 'velocity'", "valid keys", "workspace", "obstacles", "arms",
                 "objects", "planning"});
}

TEST(SceneLoaderErrors, DuplicateKeyIsRejected) {
  const std::string yaml =
      edit(kBase, "    goal: [8, 5, 0]\n", "    goal: [8, 5, 0]\n    goal: [7, 5, 0]\n");
  expectErrorAt(yaml, "goal: [7, 5, 0]", {"duplicate key 'goal'"});
}

TEST(SceneLoaderErrors, NonScalarKeyIsRejected) {
  const std::string yaml = edit(kBase, "name: mini\n", "name: mini\n? [a, b]\n: 1\n");
  expectErrorAt(yaml, "[a, b]", {"key", "found a list"});
}

// ---------------------------------------------------------------------------------------------
// Wrong types and shapes: reported at the value.

TEST(SceneLoaderErrors, StringWhereANumberIsExpected) {
  expectErrorAt(edit(kBase, "link_width: 0.3", "link_width: wide"), "wide",
                {"'right' link_width must be a number", "found 'wide'"});
  expectErrorAt(edit(kBase, "initial: [2, 5, 0]", "initial: [2, five, 0]"), "five",
                {"'box' initial", "must be a number", "found 'five'"});
  expectErrorAt(edit(kBase, "[4, 3]]", "[4, 3x]]"), "3x]", {"must be a number", "'3x'"});
  expectErrorAt(edit(kBase, "arms_required: 1", "arms_required: one"), "one",
                {"arms_required must be an integer", "found 'one'"});
  expectErrorAt(edit(kBase, "arms_required: 1", "arms_required: 1.25"), "1.25",
                {"must be an integer"});
}

TEST(SceneLoaderErrors, NumberWhereAStringIsExpected) {
  expectErrorAt(edit(kBase, "name: wall", "name: [w, a]"), "[w, a]",
                {"name must be a non-empty string", "found a list"});
  expectErrorAt(edit(kBase, "name: mini", "name: ''"), "''", {"non-empty string"});
}

TEST(SceneLoaderErrors, MappingWhereAListIsExpected) {
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "{a: 1}"), "{a: 1}",
                {"'wall' polygon must be a list", "found a mapping"});
  expectErrorAt(edit(kBase, "grasps: [[0, 0]]", "grasps: {x: 0, y: 0}"), "{x: 0",
                {"grasps must be a list", "found a mapping"});
  expectErrorAt(edit(kBase, "base: [1, 1]", "base: {x: 1, y: 1}"), "{x: 1",
                {"base", "must be a list of 2 numbers", "found a mapping"});
  const std::string yaml = R"(name: m
workspace: {min: [0, 0], max: [4, 4]}
arms: {name: a}
objects: []
)";
  expectErrorAt(yaml, "{name: a}", {"'arms' must be a list", "found a mapping"});
  expectErrorAt(
      edit(kBase, "obstacles:\n  - name: wall\n    polygon: [[4, 0], [5, 0], [5, 3], [4, 3]]",
           "obstacles: {name: wall}"),
      "{name: wall}", {"'obstacles' must be a list", "found a mapping"});
}

TEST(SceneLoaderErrors, ScalarWhereAMappingIsExpected) {
  expectErrorAt(edit(kBase, "{min: [0, 0], max: [10, 10]}", "[0, 0, 10, 10]"), "[0, 0, 10, 10]",
                {"'workspace' must be a mapping", "found a list"});
  expectErrorAt(
      edit(kBase, "  - name: wall\n    polygon: [[4, 0], [5, 0], [5, 3], [4, 3]]", "  - wall"),
      "wall", {"an obstacle must be a mapping", "found 'wall'"});
  expectErrorAt(edit(kBase, "name: mini\n", "name: mini\nplanning: fast\n"), "fast",
                {"'planning' must be a mapping"});
}

TEST(SceneLoaderErrors, WrongListLengthsForPointsAndPoses) {
  expectErrorAt(edit(kBase, "base: [9, 1]", "base: [9, 1, 0]"), "[9, 1, 0]",
                {"'right' base", "[x, y]", "must be a list of 2 numbers", "found a list of 3"});
  expectErrorAt(edit(kBase, "[5, 3], [4, 3]]", "[5, 3], [4]]"), "[4]]",
                {"'wall' polygon point 3", "list of 2 numbers", "found a list of 1"});
  expectErrorAt(edit(kBase, "initial: [2, 5, 0]", "initial: [2, 5]"), "[2, 5]",
                {"'box' initial", "[x, y, theta]", "list of 3 numbers", "found a list of 2"});
  expectErrorAt(edit(kBase, "goal: [8, 5, 0]", "goal: [8, 5, 0, 1]"), "[8, 5, 0, 1]",
                {"'box' goal", "list of 3 numbers", "found a list of 4"});
  expectErrorAt(edit(kBase, "links: [3, 3]", "links: [3]"), "[3]",
                {"links", "list of 2 numbers", "found a list of 1"});
  expectErrorAt(edit(kBase, "rest: [1.5708, 0, 0]", "rest: [1.5708, 0]"), "[1.5708, 0]",
                {"rest", "list of 3 numbers", "found a list of 2"});
  expectErrorAt(edit(kBase, "max: [10, 10]", "max: 10"), "10}",
                {"workspace max", "list of 2 numbers", "found '10'"});
  // An empty value is reported at its key (yaml-cpp marks it where the next line starts).
  expectErrorAt(edit(kBase, "initial: [2, 5, 0]", "initial:"), "initial:\n    goal",
                {"'box' initial", "list of 3 numbers", "found nothing"});
  expectErrorAt(edit(kBase, "link_width: 0.3", "link_width:"), "link_width:\n",
                {"'right' link_width must be a number", "found nothing"});
}

TEST(SceneLoaderErrors, NonFiniteNumbersAreRejected) {
  expectErrorAt(edit(kBase, "initial: [2, 5, 0]", "initial: [.inf, 5, 0]"), ".inf",
                {"'box' initial", "must be a finite number", "found .inf"});
  expectErrorAt(edit(kBase, "goal: [8, 5, 0]", "goal: [8, 5, .nan]"), ".nan",
                {"must be a finite number", ".nan"});
  expectErrorAt(edit(kBase, "link_width: 0.2", "link_width: -.inf"), "-.inf",
                {"link_width must be a finite number"});
  expectErrorAt(edit(kBase, "rest: [1.5, 0.1, 0]", "rest: [1.5, .NaN, 0]"), ".NaN",
                {"must be a finite number"});
  expectErrorAt(edit(kBase, "base: [1, 1]", "base: [1, .Inf]"), ".Inf",
                {"must be a finite number"});
  expectErrorAt(edit(kBase, "max: [10, 10]", "max: [+.INF, 10]"), "+.INF", {"finite number"});
  expectErrorAt(edit(kBase, "[4, 0], [5, 0]", "[4, 0], [nan, 0]"), "nan", {"finite number"});
  expectErrorAt(edit(kBase, "[4, 0], [5, 0]", "[4, 0], [1e999, 0]"), "1e999", {"finite number"});
}

// ---------------------------------------------------------------------------------------------
// Polygons.

TEST(SceneLoaderErrors, PolygonWithFewerThanThreeVertices) {
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [5, 0]]"),
                "[[4, 0], [5, 0]]", {"'wall' polygon", "2 vertices", ">= 3"});
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[]"), "[]",
                {"0 vertices", ">= 3"});
}

TEST(SceneLoaderErrors, CollinearPolygonIsDegenerate) {
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [5, 1], [6, 2]]"),
                "[[4, 0], [5, 1]", {"'wall' polygon", "degenerate", "collinear", "simple polygon"});
  expectErrorAt(edit(kBase, "[[-1, -0.25], [1, -0.25], [1, 0.25], [-1, 0.25]]",
                     "[[-1, 0], [0, 0], [1, 0], [0.5, 0]]"),
                "[[-1, 0], [0, 0]", {"'bar' polygon", "degenerate"});
}

TEST(SceneLoaderErrors, PolygonWithARepeatedVertex) {
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [5, 0], [5, 0], [4, 3]]"),
                "[[4, 0], [5, 0], [5, 0]", {"'wall' polygon", "repeats vertex"});
  // The first vertex given again at the end: the closing edge has zero length.
  expectErrorAt(
      edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [5, 0], [5, 3], [4, 3], [4, 0]]"),
      "[[4, 0], [5, 0], [5, 3], [4, 3], [4, 0]]", {"repeats vertex"});
}

TEST(SceneLoaderErrors, SelfIntersectingPolygonIsRejected) {
  // A bow-tie, not symmetric (non-zero signed area).
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [6, 2], [6, 0], [4, 3]]"),
                "[[4, 0], [6, 2]", {"'wall' polygon", "self-intersecting", "simple polygon"});
  // A symmetric bow-tie: its signed area is zero. (exact::polygonDefect currently calls it
  // "degenerate ... collinear" rather than self-intersecting; either way it is rejected here.)
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", "[[4, 0], [5, 3], [5, 0], [4, 3]]"),
                "[[4, 0], [5, 3]", {"'wall' polygon", "expected a simple polygon"});
}

// ---------------------------------------------------------------------------------------------
// Names.

TEST(SceneLoaderErrors, DuplicateNamesWithinAKind) {
  expectErrorAt(edit(kBase, "name: bar", "name: box"), "box\n    polygon: [[-1",
                {"duplicate name 'box'", "already used by an object", "unique"});
  expectErrorAt(edit(kBase, "name: right", "name: left"), "left\n    base: [9",
                {"duplicate name 'left'", "already used by an arm"});
}

TEST(SceneLoaderErrors, DuplicateNamesAcrossKinds) {
  // At the second use; 'name: ' is 6 characters before the name itself.
  std::string yaml = edit(kBase, "name: right", "name: wall");
  InputError e = errorOf(yaml);
  Position p = positionOf(yaml, "wall\n    base");
  EXPECT_EQ(e.line(), p.line);
  EXPECT_EQ(e.column(), p.column);
  EXPECT_THAT(e.problem(), HasSubstr("duplicate name 'wall': already used by an obstacle"));

  yaml = edit(kBase, "name: box", "name: left");
  e = errorOf(yaml);
  p = positionOf(yaml, "left\n    polygon: [[-0.5");
  EXPECT_EQ(e.line(), p.line);
  EXPECT_EQ(e.column(), p.column);
  EXPECT_THAT(e.problem(), HasSubstr("duplicate name 'left': already used by an arm"));

  yaml = edit(kBase, "name: bar", "name: wall");
  EXPECT_THAT(errorOf(yaml).problem(),
              HasSubstr("duplicate name 'wall': already used by an obstacle"));
}

// ---------------------------------------------------------------------------------------------
// Objects.

TEST(SceneLoaderErrors, ArmsRequiredMustBeOneOrTwo) {
  expectErrorAt(edit(kBase, "arms_required: 1", "arms_required: 3"), "3\n    grasps: [[0, 0]]",
                {"'box' arms_required must be 1 or 2", "found 3"});
  expectErrorAt(edit(kBase, "arms_required: 1", "arms_required: 0"), "0\n    grasps: [[0, 0]]",
                {"must be 1 or 2", "found 0"});
  expectErrorAt(edit(kBase, "arms_required: 2", "arms_required: -2"), "-2",
                {"must be 1 or 2", "found -2"});
}

TEST(SceneLoaderErrors, ArmsRequiredIsCheckedInSceneWithoutArms) {
  const std::string yaml = R"(name: paths
workspace: {min: [0, 0], max: [10, 10]}
objects:
  - name: bar
    polygon: [[-1, -0.25], [1, -0.25], [1, 0.25], [-1, 0.25]]
    arms_required: 3
    grasps: []
    initial: [5, 7, 0]
)";
  expectErrorAt(yaml, "3\n", {"must be 1 or 2"});
}

TEST(SceneLoaderErrors, ArmsRequiredLargerThanTheNumberOfArms) {
  const auto right = kBase.find("  - name: right");
  const auto objects = kBase.find("objects:");
  const std::string oneArm = kBase.substr(0, right) + kBase.substr(objects);
  expectErrorAt(oneArm, "2\n    grasps", {"'bar' needs 2 arms", "the scene has only 1"});
}

TEST(SceneLoaderErrors, TwoArmObjectNeedsTwoGrasps) {
  expectErrorAt(edit(kBase, "grasps: [[-0.75, 0], [0.75, 0]]", "grasps: [[-0.75, 0]]"),
                "[[-0.75, 0]]", {"'bar' needs two arms", "at least two grasp points", "found 1"});
}

TEST(SceneLoaderErrors, ObjectWithoutGraspsInASceneWithArms) {
  expectErrorAt(edit(kBase, "grasps: [[0, 0]]", "grasps: []"), "[]",
                {"'box' has no grasp points", "at least one"});
}

TEST(SceneLoaderErrors, GraspPointOutsideItsObject) {
  expectErrorAt(edit(kBase, "grasps: [[-0.75, 0], [0.75, 0]]", "grasps: [[-0.75, 0], [1.5, 0]]"),
                "[1.5, 0]", {"'bar' grasp 1", "[1.5, 0]", "outside the object's polygon"});
}

TEST(SceneLoaderErrors, InitialOrGoalOutsideTheWorkspace) {
  expectErrorAt(edit(kBase, "initial: [2, 5, 0]", "initial: [9.8, 5, 0]"), "[9.8, 5, 0]",
                {"'box' initial pose", "outside the workspace"});
  expectErrorAt(edit(kBase, "goal: [8, 5, 0]", "goal: [8, -3, 0]"), "[8, -3, 0]",
                {"'box' goal pose", "outside the workspace"});
  // The orientation counts: upright near the top edge, the 2-long bar pokes out.
  expectErrorAt(edit(kBase, "initial: [5, 7, 0]", "initial: [5, 9.5, 1.5708]"), "[5, 9.5, 1.5708]",
                {"'bar' initial pose", "outside the workspace"});
}

TEST(SceneLoaderErrors, EmptyObjectsList) {
  const auto objects = kBase.find("objects:");
  expectErrorAt(kBase.substr(0, objects) + "objects: []\n", "[]",
                {"'objects' is empty", "at least one movable object"});
  expectErrorAt(kBase.substr(0, objects) + "objects:\n",
                "objects:", {"'objects' must be a list", "nothing"});
}

// ---------------------------------------------------------------------------------------------
// Workspace and arms.

TEST(SceneLoaderErrors, WorkspaceMaxMustExceedMin) {
  expectErrorAt(edit(kBase, "max: [10, 10]", "max: [10, 0]"), "{min: [0, 0], max: [10, 0]}",
                {"workspace max [10, 0] must be greater than min [0, 0]"});
  expectErrorAt(edit(kBase, "max: [10, 10]", "max: [-1, 10]"), "{min: [0, 0], max: [-1, 10]}",
                {"workspace max", "greater than min"});
}

TEST(SceneLoaderErrors, ArmBaseOutsideTheWorkspace) {
  expectErrorAt(edit(kBase, "base: [9, 1]", "base: [11, 1]"), "[11, 1]",
                {"'right' base [11, 1]", "outside the workspace"});
}

TEST(SceneLoaderErrors, NonPositiveLinkLengthsAndWidth) {
  expectErrorAt(edit(kBase, "links: [3, 3]", "links: [0, 3]"), "[0, 3]",
                {"'left' link lengths must be positive"});
  expectErrorAt(edit(kBase, "links: [3.5, 2.5]", "links: [3.5, -2.5]"), "[3.5, -2.5]",
                {"'right' link lengths must be positive"});
  expectErrorAt(edit(kBase, "link_width: 0.2", "link_width: 0"), "0\n    rest: [1.5708",
                {"'left' link_width must be positive", "found 0"});
  expectErrorAt(edit(kBase, "link_width: 0.3", "link_width: -0.3"), "-0.3",
                {"link_width must be positive"});
}

// ---------------------------------------------------------------------------------------------
// Suggestions.

TEST(SceneLoaderSuggestions, NearestNameSuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> keys{"name", "polygon", "arms_required", "grasps", "initial"};
  EXPECT_EQ(nearestName("polgon", keys), "polygon");
  EXPECT_EQ(nearestName("grasp", keys), "grasps");
  EXPECT_EQ(nearestName("inital", keys), "initial");
  EXPECT_EQ(nearestName("colour", keys), "");
  EXPECT_EQ(nearestName("velocity", keys), "");
}

TEST(SceneLoaderErrors, WorkspaceSidesOutsideTheSupportedRange) {
  expectErrorAt(edit(kBase, "max: [10, 10]", "max: [1e200, 10]"), "{min: [0, 0]",
                {"workspace sides", "between"});
  expectErrorAt(edit(kBase, "max: [10, 10]", "max: [10, 1e-9]"), "{min: [0, 0]",
                {"workspace sides", "between"});
}

TEST(SceneLoaderErrors, PolygonWithTooManyVertices) {
  std::string circle = "[";
  for (int i = 0; i < 1001; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / 1001;
    circle += (i ? ", [" : "[") + std::to_string(4.5 + 0.4 * std::cos(a)) + ", " +
              std::to_string(8.5 + 0.4 * std::sin(a)) + "]";
  }
  circle += "]";
  expectErrorAt(edit(kBase, "[[4, 0], [5, 0], [5, 3], [4, 3]]", circle), "[[4.9",
                {"1001 vertices", "at most 1000"});
}

TEST(SceneLoaderErrors, ASecondYamlDocumentIsRefused) {
  expectErrorAt(kBase + "---\nname: other\n", "name: other", {"second YAML document"});
}

// fuzz/scene_loader_fuzzer found that yaml-cpp's LoadAll loops for ever, allocating, on a ','
// where a document should start. It is refused at its place.
TEST(SceneLoaderErrors, AStrayCommaIsRefusedAtItsPlace) {
  for (const std::string stray : {",", "  ,\n", "# comment\n,"}) {
    const InputError e = errorOf(stray);
    EXPECT_EQ(e.line(), stray[0] == '#' ? 2 : 1) << e.what();
    EXPECT_EQ(e.column(), stray[0] == ' ' ? 3 : 1) << e.what();
    EXPECT_THAT(e.problem(), HasSubstr("',' outside a [...] or {...}")) << e.what();
  }
  expectErrorAt("[1, 2]\n,\n", ",\n", {"',' outside"});
}

TEST(SceneLoaderErrors, NegativeNanIsNamedNonFinite) {
  const InputError e = errorOf(edit(kBase, "link_width: 0.2", "link_width: -.nan"));
  EXPECT_THAT(e.problem(), HasSubstr("finite")) << e.what();
}

TEST(SceneLoaderErrors, RepeatedGraspPoint) {
  expectErrorAt(edit(kBase, "grasps: [[-0.75, 0], [0.75, 0]]", "grasps: [[0.75, 0], [0.75, 0]]"),
                "[0.75, 0]]", {"grasp 1", "repeats grasp 0"});
}

}  // namespace
}  // namespace mamp
