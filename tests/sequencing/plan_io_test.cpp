// The mamp-plan/1 reader and writer: round trips are exact, the written layout is the binding
// one, and every kind of bad input is an InputError naming the file and the JSON path.
#include "mamp/sequencing/plan_io.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "mamp/sequencing/plan_validator.h"
#include "sequencing/plan_builder.h"

namespace mamp {
namespace {

using nlohmann::json;
using sequencing::EventType;
using sequencing::kMaxPlanNesting;
using sequencing::parsePlan;
using sequencing::Plan;
using sequencing::planToJson;
using sequencing::readPlan;
using sequencing::validatePlan;
using sequencing::writePlan;
using ::testing::HasSubstr;
using ::testing::StartsWith;

/// The one-arm plan with every event type and some stats, to exercise every field.
Plan samplePlan(const Scene& scene) {
  Plan plan = test::oneArmPlan(scene, 0.1);
  sequencing::PlanEvent e;
  e.t = plan.makespan;
  e.object = 0;
  e.fromArms = {0};
  e.toArms = {0};
  for (const EventType type : {EventType::Handoff, EventType::Swap, EventType::Regrasp}) {
    e.type = type;
    plan.events.push_back(e);
  }
  plan.stats = {{"planner", "hand"}, {"seconds", 0.125}, {"nested", {{"a", {1, 2, 3}}}}};
  // Awkward numbers survive too.
  plan.frames[1].arms[0][2] = 0.1 + 0.2;
  plan.frames[2].objects[0].theta = -std::numeric_limits<double>::denorm_min();
  plan.frames[3].objects[0].x = 1e-300;
  return plan;
}

void expectSamePlans(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.makespan, b.makespan);
  EXPECT_EQ(a.maxStep, b.maxStep);
  EXPECT_EQ(a.maxJointSpeed, b.maxJointSpeed);
  EXPECT_EQ(a.stats, b.stats);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].t, b.events[i].t) << i;
    EXPECT_EQ(a.events[i].type, b.events[i].type) << i;
    EXPECT_EQ(a.events[i].object, b.events[i].object) << i;
    EXPECT_EQ(a.events[i].fromArms, b.events[i].fromArms) << i;
    EXPECT_EQ(a.events[i].toArms, b.events[i].toArms) << i;
  }
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    const auto& fa = a.frames[k];
    const auto& fb = b.frames[k];
    ASSERT_EQ(fa.t, fb.t) << k;
    ASSERT_EQ(fa.arms, fb.arms) << k;  // bit for bit
    ASSERT_EQ(fa.objects.size(), fb.objects.size()) << k;
    for (std::size_t o = 0; o < fa.objects.size(); ++o) {
      ASSERT_EQ(fa.objects[o].x, fb.objects[o].x) << k;
      ASSERT_EQ(fa.objects[o].y, fb.objects[o].y) << k;
      ASSERT_EQ(fa.objects[o].theta, fb.objects[o].theta) << k;
    }
    ASSERT_EQ(fa.holding, fb.holding) << k;
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class PlanIoTest : public ::testing::Test {
 protected:
  void SetUp() override { scene_ = test::loadTestScene("plan_one_arm.yaml"); }
  Scene scene_;
};

TEST_F(PlanIoTest, WriteThenReadGivesTheSamePlan) {
  Plan plan = samplePlan(scene_);
  plan.maxJointSpeed = 2.5;
  const std::string path = test::temporaryDirectory() + "/plan.json";
  writePlan(plan, scene_, path);
  const Plan back = readPlan(path, scene_);
  expectSamePlans(plan, back);
  // And writing it again gives the same text.
  EXPECT_EQ(planToJson(back, scene_), readFile(path));
}

TEST_F(PlanIoTest, TwoArmPlanRoundTrips) {
  const Scene scene = test::loadTestScene("plan_two_arms.yaml");
  const Plan plan = test::twoArmPlan(scene, 0.2);
  const Plan back = parsePlan(planToJson(plan, scene), "mem", scene);
  expectSamePlans(plan, back);
  const auto report = validatePlan(scene, back);
  EXPECT_TRUE(report.valid()) << report.summary();
}

TEST_F(PlanIoTest, MaxJointSpeedIsWrittenWhenGivenAndOptionalWhenRead) {
  Plan plan = test::oneArmPlan(scene_, 0.1);
  ASSERT_EQ(plan.maxJointSpeed, 0.0);  // not given: not written
  EXPECT_EQ(planToJson(plan, scene_).find("max_joint_speed"), std::string::npos);
  // Files written before the field existed read as "not given".
  EXPECT_EQ(parsePlan(planToJson(plan, scene_), "old.json", scene_).maxJointSpeed, 0.0);
  plan.maxJointSpeed = 12.5;  // the builder's arms are fast
  const std::string text = planToJson(plan, scene_);
  EXPECT_NE(text.find("\"max_step\": 0.1,\n  \"max_joint_speed\": 12.5,\n"), std::string::npos)
      << text.substr(0, 200);
  const Plan back = parsePlan(text, "mem", scene_);
  expectSamePlans(plan, back);
  const auto report = validatePlan(scene_, back);
  EXPECT_TRUE(report.valid()) << report.summary();
}

TEST_F(PlanIoTest, WritesTheBindingLayout) {
  const Plan plan = samplePlan(scene_);
  const std::string text = planToJson(plan, scene_);
  const json j = json::parse(text);
  EXPECT_EQ(j.at("format"), "mamp-plan/1");
  EXPECT_EQ(j.at("scene"), "plan_one_arm");
  EXPECT_EQ(j.at("sequence"), json::array({"puck"}));
  EXPECT_EQ(j.at("makespan").get<double>(), plan.makespan);
  EXPECT_EQ(j.at("max_step").get<double>(), 0.1);
  EXPECT_EQ(j.at("stats"), plan.stats);
  const json& grasp = j.at("events").at(0);
  EXPECT_EQ(grasp.at("type"), "grasp");
  EXPECT_EQ(grasp.at("object"), "puck");
  EXPECT_EQ(grasp.at("from"), json::array());
  EXPECT_EQ(grasp.at("to"), json::array({"arm"}));
  EXPECT_EQ(j.at("events").at(2).at("type"), "handoff");
  EXPECT_EQ(j.at("events").at(3).at("type"), "swap");
  EXPECT_EQ(j.at("events").at(4).at("type"), "regrasp");
  const json& first = j.at("frames").at(0);
  EXPECT_EQ(first.at("t").get<double>(), 0.0);
  EXPECT_EQ(first.at("arms").at("arm").size(), 3u);
  EXPECT_EQ(first.at("objects").at("puck"), json::array({3.0, 3.0, 0.0}));
  EXPECT_TRUE(first.at("holding").at("arm").is_null());
  int held = -1;
  for (std::size_t k = 0; k < plan.frames.size() && held < 0; ++k)
    if (plan.frames[k].holding[0]) held = static_cast<int>(k);
  ASSERT_GE(held, 0);
  EXPECT_EQ(j.at("frames").at(held).at("holding").at("arm"),
            json({{"object", "puck"}, {"grasp", 0}}));
  // One frame per line, "t" first.
  std::istringstream lines(text);
  std::string line;
  int frameLines = 0;
  while (std::getline(lines, line))
    if (line.rfind("    {\"t\": ", 0) == 0 && line.find("\"arms\"") != std::string::npos)
      ++frameLines;
  EXPECT_EQ(frameLines, static_cast<int>(plan.frames.size()));
}

TEST_F(PlanIoTest, ReadsTheFormatExampleForKoga1992) {
  const Scene koga = loadScene(test::sourcePath("scenes/koga1992.yaml"));
  const std::string text = R"({
  "format": "mamp-plan/1",
  "scene": "koga1992",
  "sequence": ["OBJ_3", "OBJ_1", "OBJ_2"],
  "makespan": 93.5,
  "max_step": 0.14,
  "max_joint_speed": 1.0,
  "events": [{"t": 20.1, "type": "handoff", "object": "OBJ_3", "from": ["ARM_1"], "to": ["ARM_2"]}],
  "frames": [
    {"t": 0.0,
     "arms": {"ARM_1": [0.1, 2.5, 0.0], "ARM_2": [3.2, 2.5, 0.0]},
     "objects": {"OBJ_1": [1.0, 11.0, 0.0], "OBJ_2": [1.5, 7.0, 0.0], "OBJ_3": [1.0, 3.0, 0.0]},
     "holding": {"ARM_1": null, "ARM_2": {"object": "OBJ_3", "grasp": 0}}}
  ],
  "stats": {}
})";
  const Plan plan = parsePlan(text, "example.json", koga);
  EXPECT_EQ(plan.sequence, (std::vector<int>{2, 0, 1}));
  EXPECT_EQ(plan.makespan, 93.5);
  EXPECT_EQ(plan.maxStep, 0.14);
  EXPECT_EQ(plan.maxJointSpeed, 1.0);
  ASSERT_EQ(plan.events.size(), 1u);
  EXPECT_EQ(plan.events[0].type, EventType::Handoff);
  EXPECT_EQ(plan.events[0].object, 2);
  EXPECT_EQ(plan.events[0].fromArms, std::vector<int>{0});
  EXPECT_EQ(plan.events[0].toArms, std::vector<int>{1});
  ASSERT_EQ(plan.frames.size(), 1u);
  EXPECT_EQ(plan.frames[0].arms[1], (ArmConfig{3.2, 2.5, 0.0}));
  EXPECT_EQ(plan.frames[0].objects[1].x, 1.5);
  EXPECT_EQ(plan.frames[0].objects[1].y, 7.0);
  EXPECT_FALSE(plan.frames[0].holding[0]);
  ASSERT_TRUE(plan.frames[0].holding[1]);
  EXPECT_EQ(*plan.frames[0].holding[1], (sequencing::HeldGrasp{2, 0}));
  EXPECT_TRUE(plan.stats.is_object() && plan.stats.empty());
}

TEST_F(PlanIoTest, EventsAndStatsMayBeOmittedAndFromToToo) {
  json j = json::parse(planToJson(samplePlan(scene_), scene_));
  j.erase("stats");
  j["events"][0].erase("from");
  j["events"][1]["to"] = nullptr;
  Plan plan = parsePlan(j.dump(), "mem", scene_);
  EXPECT_TRUE(plan.stats.is_object() && plan.stats.empty());
  EXPECT_TRUE(plan.events[0].fromArms.empty());
  EXPECT_EQ(plan.events[0].toArms, std::vector<int>{0});
  EXPECT_TRUE(plan.events[1].toArms.empty());
  EXPECT_EQ(plan.events[1].fromArms, std::vector<int>{0});
  j.erase("events");
  plan = parsePlan(j.dump(), "mem", scene_);
  EXPECT_TRUE(plan.events.empty());
}

TEST_F(PlanIoTest, WriterRejectsPlansThatDoNotFitTheScene) {
  Plan plan = samplePlan(scene_);
  plan.frames[2].arms.pop_back();
  EXPECT_THROW(planToJson(plan, scene_), std::invalid_argument);
  plan = samplePlan(scene_);
  plan.frames[2].objects[0].x = std::nan("");
  EXPECT_THROW(planToJson(plan, scene_), std::invalid_argument);
  plan = samplePlan(scene_);
  plan.sequence = {3};
  EXPECT_THROW(planToJson(plan, scene_), std::invalid_argument);
}

TEST_F(PlanIoTest, UnwritableOrMissingFilesAreInputErrors) {
  const std::string dir = test::temporaryDirectory();
  try {
    writePlan(samplePlan(scene_), scene_, dir + "/no/such/dir/plan.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + "/no/such/dir/plan.json");
    EXPECT_THAT(e.problem(), HasSubstr("cannot create"));
  }
  try {
    readPlan(dir + "/absent.json", scene_);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/absent.json: error: no such file");
  }
  EXPECT_THROW(readPlan(dir, scene_), InputError);
}

// ---------------------------------------------------------------------------------------------
// Reader errors: one bad value at a time in a small valid plan

/// The message of the InputError parsing `text` throws ("" if none).
std::string errorOf(const std::string& text, const Scene& scene, InputError* out = nullptr) {
  try {
    parsePlan(text, "bad.json", scene);
  } catch (const InputError& e) {
    if (out) *out = e;
    return e.what();
  }
  return "";
}

struct BadCase {
  const char* name;
  std::function<void(json&)> mutate;
  const char* expected;  // the whole message after "bad.json: error: ", or a prefix of it
};

// Test names and ctest listings show the case's name, not its bytes.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class PlanReaderError : public ::testing::TestWithParam<BadCase> {};

TEST_P(PlanReaderError, IsAnInputErrorNamingThePathAndTheProblem) {
  const Scene scene = test::loadTestScene("plan_one_arm.yaml");
  Plan plan = test::oneArmPlan(scene, 0.1);
  json j = json::parse(planToJson(plan, scene));
  ASSERT_GT(j["frames"].size(), 3u);
  ASSERT_GT(j["events"].size(), 0u);
  GetParam().mutate(j);
  const std::string message = errorOf(j.dump(), scene);
  EXPECT_THAT(message, StartsWith(std::string("bad.json: error: ") + GetParam().expected));
}

// clang-format off
const BadCase kBadCases[] = {
  {"NotAnObject", [](json& j) { j = json::array({1, 2}); },
   "a plan file must be a JSON object, got array"},
  {"MissingFormat", [](json& j) { j.erase("format"); },
   "missing key 'format' (expected \"mamp-plan/1\")"},
  {"WrongFormat", [](json& j) { j["format"] = "mamp-plan/2"; },
   "format: unsupported format \"mamp-plan/2\"; expected \"mamp-plan/1\""},
  {"FormatNotAString", [](json& j) { j["format"] = 1; },
   "format: unsupported format 1"},
  {"SceneMismatch", [](json& j) { j["scene"] = "koga1992"; },
   "scene: the plan is for scene 'koga1992', but the scene is 'plan_one_arm'"},
  {"UnknownTopLevelKey", [](json& j) { j["framez"] = j["frames"]; },
   "framez: unknown key 'framez' in the plan; did you mean 'frames'?"},
  {"MissingFrames", [](json& j) { j.erase("frames"); }, "missing key 'frames'"},
  {"FramesNotAnArray", [](json& j) { j["frames"] = 3; },
   "frames: expected an array of frames, got number"},
  {"SequenceUnknownObject", [](json& j) { j["sequence"][0] = "pack"; },
   "sequence[0]: unknown object 'pack' (scene 'plan_one_arm'); did you mean 'puck'?"},
  {"SequenceNotStrings", [](json& j) { j["sequence"] = json::array({0}); },
   "sequence[0]: expected a string, got number"},
  {"MakespanNotANumber", [](json& j) { j["makespan"] = "long"; },
   "makespan: expected a number, got string"},
  {"MaxStepNotPositive", [](json& j) { j["max_step"] = 0.0; },
   "max_step: must be positive, got 0.0"},
  {"MaxJointSpeedNotPositive", [](json& j) { j["max_joint_speed"] = -1.0; },
   "max_joint_speed: must be positive, got -1.0"},
  {"MaxJointSpeedNotANumber", [](json& j) { j["max_joint_speed"] = "fast"; },
   "max_joint_speed: expected a number, got string"},
  {"NegativeMakespan", [](json& j) { j["makespan"] = -1.0; },
   "makespan: must not be negative"},
  {"StatsNotAnObject", [](json& j) { j["stats"] = json::array(); },
   "stats: expected an object, got array"},
  {"FrameTimeNull", [](json& j) { j["frames"][2]["t"] = nullptr; },
   "frames[2].t: expected a number, got null"},
  {"FrameMissingTime", [](json& j) { j["frames"][2].erase("t"); },
   "frames[2]: missing key 't'"},
  {"FrameUnknownKey", [](json& j) { j["frames"][1]["holdng"] = 1; },
   "frames[1].holdng: unknown key 'holdng' in a frame; did you mean 'holding'?"},
  {"UnknownArm", [](json& j) { j["frames"][3]["arms"]["ARM_3"] = json::array({0, 0, 0}); },
   "frames[3].arms.ARM_3: unknown arm 'ARM_3' (scene 'plan_one_arm')"},
  {"UnknownObject", [](json& j) { j["frames"][3]["objects"]["pack"] = json::array({0, 0, 0}); },
   "frames[3].objects.pack: unknown object 'pack' (scene 'plan_one_arm'); did you mean 'puck'?"},
  {"MissingArm", [](json& j) { j["frames"][2]["arms"].erase("arm"); },
   "frames[2].arms: missing arm 'arm' (every frame lists every arm)"},
  {"MissingObject", [](json& j) { j["frames"][2]["objects"].erase("puck"); },
   "frames[2].objects: missing object 'puck' (every frame lists every object)"},
  {"MissingHoldingArm", [](json& j) { j["frames"][2]["holding"].erase("arm"); },
   "frames[2].holding: missing arm 'arm'"},
  {"ArmsNotAnObject", [](json& j) { j["frames"][1]["arms"] = json::array(); },
   "frames[1].arms: expected an object with one entry per scene arm, got array"},
  {"ShortArmArray", [](json& j) { j["frames"][1]["arms"]["arm"] = json::array({1.0, 2.0}); },
   "frames[1].arms.arm: expected 3 numbers [q1, q2, q3], got 2 values"},
  {"LongPoseArray", [](json& j) { j["frames"][1]["objects"]["puck"] = json::array({1, 2, 3, 4}); },
   "frames[1].objects.puck: expected 3 numbers [x, y, theta], got 4 values"},
  {"PoseNotAnArray", [](json& j) { j["frames"][1]["objects"]["puck"] = 3; },
   "frames[1].objects.puck: expected 3 numbers [x, y, theta], got number"},
  {"NonNumber", [](json& j) { j["frames"][1]["objects"]["puck"][2] = "0"; },
   "frames[1].objects.puck[2]: expected a number, got string"},
  {"BooleanIsNotANumber", [](json& j) { j["frames"][1]["arms"]["arm"][0] = true; },
   "frames[1].arms.arm[0]: expected a number, got boolean"},
  {"HoldingNotNullOrObject", [](json& j) { j["frames"][1]["holding"]["arm"] = "puck"; },
   "frames[1].holding.arm: expected null or {\"object\": name, \"grasp\": index}, got string"},
  {"HoldingUnknownObject",
   [](json& j) { j["frames"][1]["holding"]["arm"] = {{"object", "box"}, {"grasp", 0}}; },
   "frames[1].holding.arm.object: unknown object 'box'"},
  {"HoldingGraspOutOfRange",
   [](json& j) { j["frames"][1]["holding"]["arm"] = {{"object", "puck"}, {"grasp", 1}}; },
   "frames[1].holding.arm.grasp: grasp index 1 out of range: object 'puck' has 1 grasp point"},
  {"HoldingGraspNotAnInteger",
   [](json& j) { j["frames"][1]["holding"]["arm"] = {{"object", "puck"}, {"grasp", 0.5}}; },
   "frames[1].holding.arm.grasp: expected a grasp index (an integer from 0 to 0), got 0.5"},
  {"HoldingGraspNegative",
   [](json& j) { j["frames"][1]["holding"]["arm"] = {{"object", "puck"}, {"grasp", -1}}; },
   "frames[1].holding.arm.grasp: expected a grasp index"},
  {"HoldingMissingGrasp",
   [](json& j) { j["frames"][1]["holding"]["arm"] = {{"object", "puck"}}; },
   "frames[1].holding.arm: missing key 'grasp'"},
  {"UnknownEventType", [](json& j) { j["events"][0]["type"] = "grab"; },
   "events[0].type: unknown event type 'grab'; expected grasp, release, handoff, swap or "
   "regrasp (did you mean 'grasp'?)"},
  {"EventUnknownArm", [](json& j) { j["events"][0]["to"] = json::array({"arm", "ARM_9"}); },
   "events[0].to[1]: unknown arm 'ARM_9'"},
  {"EventArmTwice", [](json& j) { j["events"][0]["to"] = json::array({"arm", "arm"}); },
   "events[0].to[1]: arm 'arm' is listed twice"},
  {"EventUnknownObject", [](json& j) { j["events"][0]["object"] = "pucks"; },
   "events[0].object: unknown object 'pucks' (scene 'plan_one_arm'); did you mean 'puck'?"},
  {"EventMissingTime", [](json& j) { j["events"][0].erase("t"); },
   "events[0]: missing key 't'"},
  {"EventUnknownKey", [](json& j) { j["events"][0]["form"] = json::array(); },
   "events[0].form: unknown key 'form' in an event; did you mean 'from'?"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Cases, PlanReaderError, ::testing::ValuesIn(kBadCases),
                         [](const auto& param) { return std::string(param.param.name); });

TEST_F(PlanIoTest, MalformedJsonGivesLineColumnAndByte) {
  const std::string text = "{\n  \"format\": \"mamp-plan/1\",\n  \"scene\": }\n";
  InputError error("", 0, 0, "");
  const std::string message = errorOf(text, scene_, &error);
  EXPECT_EQ(error.file(), "bad.json");
  EXPECT_EQ(error.line(), 3);
  EXPECT_EQ(error.column(), 12);
  EXPECT_THAT(message, StartsWith("bad.json:3:12: error: malformed JSON (byte 41): "));
  EXPECT_THAT(message, HasSubstr("syntax error"));
  EXPECT_THAT(errorOf("", scene_), HasSubstr("malformed JSON"));
  EXPECT_THAT(errorOf("{\"format\": \"mamp-plan/1\"} trailing", scene_),
              HasSubstr("malformed JSON"));
}

TEST_F(PlanIoTest, NonFiniteNumbersNameTheirPath) {
  // JSON has no infinity; a number too large for a double is the way one gets in.
  json j = json::parse(planToJson(test::oneArmPlan(scene_, 0.1), scene_));
  j["frames"][1]["objects"]["puck"][1] = 123456.5;
  std::string text = j.dump();
  text.replace(text.find("123456.5"), 8, "1e999");
  EXPECT_THAT(errorOf(text, scene_),
              StartsWith("bad.json: error: frames[1].objects.puck[1]: number is not finite"));
  text = j.dump();
  text.replace(text.find("123456.5"), 8, "-1e400");
  EXPECT_THAT(errorOf(text, scene_), HasSubstr("frames[1].objects.puck[1]: number is not finite"));
  // In an object member too.
  text = j.dump();
  const auto at = text.find("\"makespan\":") + 11;
  text.replace(at, text.find(',', at) - at, "1e999");
  EXPECT_THAT(errorOf(text, scene_), HasSubstr("makespan: number is not finite"));
  EXPECT_THAT(errorOf(R"({"format": "mamp-plan/1", "makespan": NaN})", scene_),
              HasSubstr("malformed JSON"));
}

TEST_F(PlanIoTest, DuplicateKeysAreRejectedWithTheirPath) {
  json j = json::parse(planToJson(test::oneArmPlan(scene_, 0.1), scene_));
  std::string text = j.dump();
  // A second "arm" entry in frames[0].arms.
  const std::string arms = "\"arms\":{\"arm\":";
  const auto at = text.find(arms);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + arms.size() - 6, "\"arm\":[0,0,0],");
  EXPECT_THAT(errorOf(text, scene_),
              StartsWith("bad.json: error: frames[0].arms.arm: duplicate key 'arm'"));
  EXPECT_THAT(errorOf(R"({"format": "mamp-plan/1", "format": "mamp-plan/1"})", scene_),
              StartsWith("bad.json: error: format: duplicate key 'format'"));
}

/// `levels` objects nested as {"a": {"a": ... 1 ...}}, or arrays [[... 1 ...]].
std::string nested(int levels, bool arrays) {
  std::string text;
  text.reserve(static_cast<std::size_t>(levels) * 6 + 1);
  for (int i = 0; i < levels; ++i) text += arrays ? "[" : "{\"a\": ";
  text += "1";
  for (int i = 0; i < levels; ++i) text += arrays ? "]" : "}";
  return text;
}

/// The one-arm plan's text with `stats` (the outermost of `stats` is the stats object).
std::string withStats(const Scene& scene, const std::string& stats) {
  json j = json::parse(planToJson(test::oneArmPlan(scene, 0.1), scene));
  j.erase("stats");
  std::string text = j.dump();
  text.insert(text.rfind('}'), ", \"stats\": " + stats);
  return text;
}

TEST_F(PlanIoTest, JsonNestedDeeperThanTheLimitIsAnInputErrorNotACrash) {
  // 100,000 levels used to crash the reader (a recursive copy of the stats overflowed the stack).
  std::string expectedPath = "stats";
  for (int level = 3; level <= kMaxPlanNesting + 1; ++level) expectedPath += ".a";
  const std::string deep = withStats(scene_, nested(100000, false));
  InputError error("", 0, 0, "");
  EXPECT_EQ(errorOf(deep, scene_, &error), "bad.json: error: " + expectedPath +
                                               ": JSON nested deeper than 64 levels of arrays " +
                                               "and objects (the limit of a plan file)");
  EXPECT_EQ(error.file(), "bad.json");

  // Arrays count the same; the path names the element where the limit is crossed.
  std::string arrayPath = "stats.x";
  for (int level = 4; level <= kMaxPlanNesting + 1; ++level) arrayPath += "[0]";
  EXPECT_THAT(errorOf(withStats(scene_, "{\"x\": " + nested(100000, true) + "}"), scene_),
              StartsWith("bad.json: error: " + arrayPath + ": JSON nested deeper than 64"));

  // Exactly at the limit is fine: the plan object, stats and 62 objects in it; one more is not.
  const Plan plan = parsePlan(withStats(scene_, nested(kMaxPlanNesting - 1, false)), "ok", scene_);
  const json* inner = &plan.stats;
  int objects = 0;
  while (inner->is_object()) inner = &inner->at("a"), ++objects;
  EXPECT_EQ(objects, kMaxPlanNesting - 1);
  EXPECT_THAT(errorOf(withStats(scene_, nested(kMaxPlanNesting, false)), scene_),
              HasSubstr("JSON nested deeper than 64 levels"));
  const auto report = validatePlan(scene_, plan);
  EXPECT_TRUE(report.valid()) << report.summary();
}

TEST_F(PlanIoTest, ReadPlanRejectsADeepFileToo) {
  const std::string path = test::temporaryDirectory() + "/deep.json";
  std::ofstream(path) << withStats(scene_, nested(100000, true));
  try {
    readPlan(path, scene_);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.problem(), HasSubstr("JSON nested deeper than 64 levels"));
  }
}

}  // namespace
}  // namespace mamp
