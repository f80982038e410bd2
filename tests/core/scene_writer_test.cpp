// The scene writer's text loads back as the same scene, for every bundled scene; and every
// number it writes reads as a number in YAML 1.1 (PyYAML's resolver patterns, and PyYAML itself)
// and YAML 1.2 (the core schema's patterns), not only in yaml-cpp.
#include "mamp/core/scene_writer.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <regex>

#include <gtest/gtest.h>

#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

void expectSamePolygon(const Polygon& a, const Polygon& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
}

void expectSamePose(const Pose2& a, const Pose2& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.workspace.min, b.workspace.min);
  EXPECT_EQ(a.workspace.max, b.workspace.max);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    expectSamePolygon(a.obstacles[i].polygon, b.obstacles[i].polygon);
  }
  ASSERT_EQ(a.arms.size(), b.arms.size());
  for (std::size_t i = 0; i < a.arms.size(); ++i) {
    EXPECT_EQ(a.arms[i].name, b.arms[i].name);
    EXPECT_EQ(a.arms[i].base, b.arms[i].base);
    EXPECT_EQ(a.arms[i].link1, b.arms[i].link1);
    EXPECT_EQ(a.arms[i].link2, b.arms[i].link2);
    EXPECT_EQ(a.arms[i].linkWidth, b.arms[i].linkWidth);
    EXPECT_EQ(a.arms[i].rest, b.arms[i].rest);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const auto& x = a.objects[i];
    const auto& y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    expectSamePolygon(x.polygon, y.polygon);
    EXPECT_EQ(x.armsRequired, y.armsRequired);
    EXPECT_EQ(x.grasps, y.grasps);
    expectSamePose(x.initial, y.initial);
    ASSERT_EQ(x.goal.has_value(), y.goal.has_value());
    if (x.goal) expectSamePose(*x.goal, *y.goal);
  }
  EXPECT_EQ(a.planning.node.size(), b.planning.node.size());
}

TEST(SceneWriter, EveryBundledSceneRoundTrips) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("scenes"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene original = loadScene(entry.path().string());
    const Scene reread = parseScene(sceneToYaml(original, "a comment\nof two lines"), "written");
    expectSameScene(original, reread);
    ++scenes;
  }
  EXPECT_GE(scenes, 9);
}

TEST(SceneWriter, EditedGoalsAndAwkwardNamesSurvive) {
  Scene scene = loadScene(test::sourcePath("scenes/one_arm.yaml"));
  scene.name = "a \"quoted\" name: with colon";
  scene.objects[0].goal = Pose2{3.0 + 1.0 / 3.0, 2.0, -0.1};
  const Scene reread = parseScene(sceneToYaml(scene), "written");
  expectSameScene(scene, reread);
  scene.objects[0].goal.reset();
  EXPECT_FALSE(parseScene(sceneToYaml(scene), "written").objects[0].goal.has_value());
}

// PyYAML's int (decimal) and float patterns (resolver.py, YAML 1.1; PyYAML wants a digit before
// the '.'), and the YAML 1.2 core schema's int and float patterns.
bool yaml11Number(const std::string& text) {
  static const std::regex pattern(
      "[-+]?(0|[1-9][0-9_]*)|[-+]?[0-9][0-9_]*\\.[0-9_]*([eE][-+][0-9]+)?");
  return std::regex_match(text, pattern);
}
bool yaml12Number(const std::string& text) {
  static const std::regex pattern(
      "[-+]?[0-9]+|[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
  return std::regex_match(text, pattern);
}

void expectPortableNumber(double value) {
  const std::string text = formatNumber(value);
  EXPECT_TRUE(yaml11Number(text)) << text << " is no YAML 1.1 number";
  EXPECT_TRUE(yaml12Number(text)) << text << " is no YAML 1.2 number";
  double back = 0.0;  // from_chars, unlike stod, takes subnormals
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), back);
  EXPECT_TRUE(error == std::errc() && end == text.data() + text.size()) << text;
  EXPECT_EQ(back, value) << text;  // round trip
}

TEST(SceneWriter, NumbersAreShortAndPortable) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(55.0), "55");
  EXPECT_EQ(formatNumber(-9e-4), "-0.0009");  // to_chars' shortest form is "-9e-04"
  EXPECT_EQ(formatNumber(1e-5), "0.00001");
  EXPECT_EQ(formatNumber(1e-7), "1.0e-07");
  EXPECT_EQ(formatNumber(1e-300), "1.0e-300");
  EXPECT_EQ(formatNumber(1.5e22), "1.5e+22");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(formatPoint(Vec2(1.5, -2.0)), "[1.5, -2]");
  for (double v : {-9e-4, 1e-300, 5e-324, 1e22, 1.7976931348623157e308, -2.2250738585072014e-308,
                   123456.789, 2.5e-10, -3e15, 1.0 / 3.0, 0.02499978058040142})
    expectPortableNumber(v);
  // Seeded doubles of every magnitude.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-320, 300);
  for (int i = 0; i < 5000; ++i)
    expectPortableNumber(mantissa(rng) * std::pow(10.0, exponent(rng)));
}

/// Every scalar of the YAML text, with its tag ("?" for plain scalars).
void forEachScalar(const YAML::Node& node, const std::function<void(const YAML::Node&)>& visit) {
  if (node.IsMap())
    for (const auto& entry : node) forEachScalar(entry.second, visit);
  else if (node.IsSequence())
    for (const auto& element : node) forEachScalar(element, visit);
  else if (node.IsScalar())
    visit(node);
}

Scene sceneWithAwkwardNumbers() {
  Scene scene = loadScene(test::sourcePath("scenes/one_arm.yaml"));
  scene.objects[0].goal = Pose2{3.0 + 1e-4, 2.0 - 9e-4, -9e-4};
  scene.objects[0].grasps[0] += Vec2(1e-7, -3e-9);
  scene.obstacles.push_back({"tiny", Polygon{{{1e-5, 1e-5}, {2e-5, 1e-5}, {2e-5, 3e-5}}}});
  scene.planning.node = YAML::Load(
      "{time_limit: 1e-3, position_cells: 08, label: '1e-3', "
      "ratio: .5, seeds: [1E2, 7]}");
  return scene;
}

TEST(SceneWriter, EveryWrittenNumberReadsAsANumberInYaml11And12) {
  const Scene scene = sceneWithAwkwardNumbers();
  const std::string text = sceneToYaml(scene);
  int numbers = 0;
  forEachScalar(YAML::Load(text), [&](const YAML::Node& scalar) {
    double value = 0.0;
    if (scalar.Tag() != "?" || !YAML::convert<double>::decode(scalar, value)) return;
    ++numbers;  // yaml-cpp reads it as a number: so must the others
    EXPECT_TRUE(yaml11Number(scalar.Scalar())) << scalar.Scalar();
    EXPECT_TRUE(yaml12Number(scalar.Scalar())) << scalar.Scalar();
  });
  EXPECT_GT(numbers, 40);
  EXPECT_NE(text.find("time_limit: 0.001"), std::string::npos) << text;
  EXPECT_NE(text.find("label: \"1e-3\""), std::string::npos) << text;  // a quoted string stays one
  const Scene reread = parseScene(text, "written");
  expectSameScene(scene, reread);
  EXPECT_EQ(reread.planning.node["time_limit"].as<double>(), 1e-3);
  EXPECT_EQ(reread.planning.node["label"].Tag(), "!");
}

TEST(SceneWriter, PyYamlReadsEveryNumberAsANumber) {
  // PyYAML (python3-yaml, scripts/install-deps.sh) is the YAML 1.1 reader researchers script with.
  const std::string dir = test::temporaryDirectory();
  std::ofstream(dir + "/scene.yaml") << sceneToYaml(sceneWithAwkwardNumbers());
  std::ofstream(dir + "/check.py")
      << "import sys, yaml\n"
         "d = yaml.safe_load(open(sys.argv[1]))\n"
         "def numbers(x):\n"
         "    if isinstance(x, dict): return [n for v in x.values() for n in numbers(v)]\n"
         "    if isinstance(x, list): return [n for v in x for n in numbers(v)]\n"
         "    return [x]\n"
         "geometry = [d['workspace'], d['obstacles'], d['arms'],\n"
         "            [{k: v for k, v in o.items() if k != 'name'} for o in d['objects']]]\n"
         "values = [v for v in numbers(geometry) if not isinstance(v, str) or v[:1].isdigit()\n"
         "          or v[:1] in '-+.']\n"
         "bad = [v for v in values if not isinstance(v, (int, float))]\n"
         "bad += [v for k, v in d['planning'].items() if k != 'label' and isinstance(v, str)]\n"
         "print(len(values), 'numbers; not numbers:', bad)\n"
         "sys.exit(1 if bad or len(values) < 40 else 0)\n";
  const std::string command = "python3 " + dir + "/check.py " + dir + "/scene.yaml 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  ASSERT_EQ(output.find("No module named 'yaml'"), std::string::npos)
      << "python3-yaml is missing: run scripts/install-deps.sh";
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
}

}  // namespace
}  // namespace mamp
