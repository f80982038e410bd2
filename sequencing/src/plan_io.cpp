#include "mamp/sequencing/plan_io.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "mamp/core/input_error.h"
#include "mamp/core/utf8_text.h"

namespace mamp::sequencing {

namespace {

using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Reading

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string inQuotes(const std::string& text) {
  return "'" + text + "'";
}

/// Tracks the JSON path as nlohmann parses, through its parser callback: nlohmann keeps the last
/// of duplicate keys silently, so this rejects them, and when the parse fails on a number that
/// overflows a double it tells where that number is. Copies share one state (nlohmann copies the
/// callback).
class PathTracker {
 public:
  explicit PathTracker(std::string source) : state_(std::make_shared<State>()) {
    state_->source = std::move(source);
  }

  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    auto& stack = state_->stack;
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        enterValue();
        // `depth` counts the arrays and objects around this one; the plan object is at depth 0.
        if (depth >= kMaxPlanNesting) {
          const std::string at = path(false);
          throw InputError(state_->source, 0, 0,
                           (at.empty() ? "" : at + ": ") + "JSON nested deeper than " +
                               std::to_string(kMaxPlanNesting) +
                               " levels of arrays and objects (the limit of a plan file)");
        }
        stack.push_back({event == json::parse_event_t::object_start, 0, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case json::parse_event_t::key: {
        Level& top = stack.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw InputError(
              state_->source, 0, 0,
              path(false) + ": duplicate key " + inQuotes(top.key) + " (keys must be unique)");
        break;
      }
      case json::parse_event_t::value:
        enterValue();
        break;
    }
    return true;
  }

  /// The path of the value being read when the parse stopped (not yet reported to the callback).
  std::string pendingPath() const { return path(true); }

 private:
  struct Level {
    bool object = true;
    std::size_t count = 0;  // arrays: elements begun so far
    std::string key;        // objects: the member being read
    std::unordered_set<std::string> keys;
  };
  struct State {
    std::string source;
    std::vector<Level> stack;
  };

  void enterValue() {
    auto& stack = state_->stack;
    if (!stack.empty() && !stack.back().object) ++stack.back().count;
  }

  std::string path(bool pending) const {
    std::string out;
    const auto& stack = state_->stack;
    for (std::size_t i = 0; i < stack.size(); ++i) {
      const Level& level = stack[i];
      const bool innermost = i + 1 == stack.size();
      const std::size_t index = pending && innermost ? level.count : level.count - 1;
      out = level.object ? child(out, level.key) : element(out, index);
    }
    return out;
  }

  std::shared_ptr<State> state_;
};

/// The 1-based line and column of the 1-based byte position nlohmann reports.
std::pair<int, int> lineAndColumn(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return {line, static_cast<int>(end - lineStart) + 1};
}

/// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1,
/// column 2: " prefix (the position goes into the InputError's line and column instead).
std::string parseErrorDetail(const std::string& what) {
  std::string detail = what;
  const auto bracket = detail.find("] ");
  if (bracket != std::string::npos) detail = detail.substr(bracket + 2);
  const auto colon = detail.find(": ");
  if (detail.rfind("parse error", 0) == 0 && colon != std::string::npos)
    detail = detail.substr(colon + 2);
  return detail;
}

class PlanParser {
 public:
  PlanParser(std::string source, const Scene& scene) : source_(std::move(source)), scene_(scene) {
    for (const auto& arm : scene.arms) armNames_.push_back(arm.name);
    for (const auto& object : scene.objects) objectNames_.push_back(object.name);
  }

  Plan parse(const std::string& text) {
    requireUtf8(text, source_);
    json root;
    const PathTracker tracker(source_);
    // nlohmann parses without recursion, but copying, comparing and dumping a value recurse, and
    // a document nested 100,000 deep overflows the stack: the tracker stops at kMaxPlanNesting.
    try {
      root = json::parse(text, tracker);
    } catch (const json::parse_error& e) {
      const auto [line, column] = lineAndColumn(text, e.byte);
      throw InputError(
          source_, line, column,
          "malformed JSON (byte " + std::to_string(e.byte) + "): " + parseErrorDetail(e.what()));
    } catch (const json::out_of_range& e) {
      // nlohmann refuses numbers that overflow a double (id 406) instead of making them infinite.
      const std::string at = tracker.pendingPath();
      throw InputError(source_, 0, 0,
                       (at.empty() ? "" : at + ": ") + "number is not finite (" +
                           parseErrorDetail(e.what()) + ")");
    }
    if (!root.is_object())
      fail("", "a plan file must be a JSON object, got " + std::string(root.type_name()));

    // The format first: a file of another kind should be reported as that, not by its details.
    const auto format = root.find("format");
    if (format == root.end())
      fail("", std::string("missing key 'format' (expected \"") + kPlanFormat + "\")");
    if (!format->is_string() || format->get<std::string>() != kPlanFormat)
      fail("format", "unsupported format " + format->dump() + "; expected \"" + kPlanFormat + "\"");
    expectKeys(root, "", "the plan",
               {"format", "scene", "sequence", "makespan", "max_step", "max_joint_speed", "events",
                "frames", "stats"});

    Plan plan;
    plan.scene = string(require(root, "scene", ""), "scene");
    if (plan.scene != scene_.name)
      fail("scene", "the plan is for scene " + inQuotes(plan.scene) + ", but the scene is " +
                        inQuotes(scene_.name) +
                        (scene_.sourceFile.empty() ? "" : " (" + scene_.sourceFile + ")"));

    const json& sequence = require(root, "sequence", "");
    expectArray(sequence, "sequence", "an array of object names");
    for (std::size_t i = 0; i < sequence.size(); ++i)
      plan.sequence.push_back(objectName(sequence[i], element("sequence", i)));

    plan.makespan = number(require(root, "makespan", ""), "makespan");
    if (plan.makespan < 0.0)
      fail("makespan", "must not be negative, got " + format17(plan.makespan));
    plan.maxStep = number(require(root, "max_step", ""), "max_step");
    if (plan.maxStep <= 0.0) fail("max_step", "must be positive, got " + format17(plan.maxStep));
    if (const auto speed = root.find("max_joint_speed"); speed != root.end()) {
      plan.maxJointSpeed = number(*speed, "max_joint_speed");
      if (plan.maxJointSpeed <= 0.0)
        fail("max_joint_speed", "must be positive, got " + format17(plan.maxJointSpeed));
    }

    if (const auto events = root.find("events"); events != root.end()) {
      expectArray(*events, "events", "an array of events");
      plan.events.reserve(events->size());
      for (std::size_t i = 0; i < events->size(); ++i)
        plan.events.push_back(parseEvent((*events)[i], element("events", i)));
    }

    const json& frames = require(root, "frames", "");
    expectArray(frames, "frames", "an array of frames");
    plan.frames.reserve(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      plan.frames.push_back(parseFrame(frames[i], element("frames", i)));

    if (const auto stats = root.find("stats"); stats != root.end()) {
      if (!stats->is_object())
        fail("stats", "expected an object, got " + std::string(stats->type_name()));
      plan.stats = std::move(*stats);
    }
    return plan;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(source_, 0, 0, path.empty() ? problem : path + ": " + problem);
  }

  static std::string format17(double value) { return json(value).dump(); }

  const json& require(const json& object, const char* key, const std::string& path) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(path, std::string("missing key ") + inQuotes(key));
    return *it;
  }

  void expectObject(const json& value, const std::string& path, const std::string& what) const {
    if (!value.is_object()) fail(path, "expected " + what + ", got " + value.type_name());
  }

  void expectArray(const json& value, const std::string& path, const std::string& what) const {
    if (!value.is_array()) fail(path, "expected " + what + ", got " + value.type_name());
  }

  void expectKeys(const json& object, const std::string& path, const std::string& what,
                  const std::vector<std::string>& allowed) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
      const std::string near = nearestName(it.key(), allowed);
      fail(child(path, it.key()),
           "unknown key " + inQuotes(it.key()) + " in " + what +
               (near.empty() ? "" : "; did you mean " + inQuotes(near) + "?"));
    }
  }

  double number(const json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, std::string("expected a number, got ") + value.type_name());
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(path, "number is not finite (" + value.dump() + ")");
    return v;
  }

  std::string string(const json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, std::string("expected a string, got ") + value.type_name());
    return value.get<std::string>();
  }

  std::string unknownName(const std::string& kind, const std::string& name,
                          const std::vector<std::string>& names) const {
    const std::string near = nearestName(name, names);
    return "unknown " + kind + " " + inQuotes(name) + " (scene " + inQuotes(scene_.name) + ")" +
           (near.empty() ? "" : "; did you mean " + inQuotes(near) + "?");
  }

  int armIndex(const std::string& name, const std::string& path) const {
    const int index = scene_.armIndex(name);
    if (index < 0) fail(path, unknownName("arm", name, armNames_));
    return index;
  }

  int objectIndex(const std::string& name, const std::string& path) const {
    const int index = scene_.objectIndex(name);
    if (index < 0) fail(path, unknownName("object", name, objectNames_));
    return index;
  }

  int objectName(const json& value, const std::string& path) const {
    return objectIndex(string(value, path), path);
  }

  std::array<double, 3> triple(const json& value, const std::string& path,
                               const char* layout) const {
    if (!value.is_array() || value.size() != 3)
      fail(path, std::string("expected 3 numbers ") + layout + ", got " +
                     (value.is_array() ? std::to_string(value.size()) + " values"
                                       : std::string(value.type_name())));
    return {number(value[0], element(path, 0)), number(value[1], element(path, 1)),
            number(value[2], element(path, 2))};
  }

  std::vector<int> armList(const json& value, const std::string& path) const {
    expectArray(value, path, "an array of arm names");
    std::vector<int> arms;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string at = element(path, i);
      const int arm = armIndex(string(value[i], at), at);
      if (std::find(arms.begin(), arms.end(), arm) != arms.end())
        fail(at, "arm " + inQuotes(value[i].get<std::string>()) + " is listed twice");
      arms.push_back(arm);
    }
    return arms;
  }

  PlanEvent parseEvent(const json& value, const std::string& path) const {
    expectObject(value, path, "an event object");
    expectKeys(value, path, "an event", {"t", "type", "object", "from", "to"});
    PlanEvent event;
    event.t = number(require(value, "t", path), child(path, "t"));
    const std::string typePath = child(path, "type");
    const std::string type = string(require(value, "type", path), typePath);
    const auto parsed = eventTypeFromString(type);
    if (!parsed) {
      const std::vector<std::string> types = {"grasp", "release", "handoff", "swap", "regrasp"};
      const std::string near = nearestName(type, types);
      fail(typePath, "unknown event type " + inQuotes(type) +
                         "; expected grasp, release, handoff, swap or regrasp" +
                         (near.empty() ? "" : " (did you mean " + inQuotes(near) + "?)"));
    }
    event.type = *parsed;
    event.object = objectName(require(value, "object", path), child(path, "object"));
    // "from" and "to" may be omitted or null where no arm lets go or takes hold.
    if (const auto from = value.find("from"); from != value.end() && !from->is_null())
      event.fromArms = armList(*from, child(path, "from"));
    if (const auto to = value.find("to"); to != value.end() && !to->is_null())
      event.toArms = armList(*to, child(path, "to"));
    return event;
  }

  /// A mapping with one entry per scene arm (`isArm`) or object, each read by `read`.
  template <typename Read>
  void perBody(const json& value, const std::string& path, bool isArm, Read read) const {
    const std::size_t count = isArm ? scene_.arms.size() : scene_.objects.size();
    const char* kind = isArm ? "arm" : "object";
    expectObject(value, path, std::string("an object with one entry per scene ") + kind);
    std::vector<bool> seen(count, false);
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string at = child(path, it.key());
      const int index = isArm ? armIndex(it.key(), at) : objectIndex(it.key(), at);
      seen[index] = true;
      read(index, it.value(), at);
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (!seen[i])
        fail(path, std::string("missing ") + kind + " " +
                       inQuotes(isArm ? scene_.arms[i].name : scene_.objects[i].name) +
                       " (every frame lists every " + kind + ")");
    }
  }

  PlanFrame parseFrame(const json& value, const std::string& path) const {
    expectObject(value, path, "a frame object");
    expectKeys(value, path, "a frame", {"t", "arms", "objects", "holding"});
    PlanFrame frame;
    frame.t = number(require(value, "t", path), child(path, "t"));
    frame.arms.resize(scene_.arms.size());
    frame.objects.resize(scene_.objects.size());
    frame.holding.resize(scene_.arms.size());
    perBody(require(value, "arms", path), child(path, "arms"), true,
            [&](int arm, const json& q, const std::string& at) {
              frame.arms[arm] = triple(q, at, "[q1, q2, q3]");
            });
    perBody(require(value, "objects", path), child(path, "objects"), false,
            [&](int object, const json& pose, const std::string& at) {
              const auto p = triple(pose, at, "[x, y, theta]");
              frame.objects[object] = Pose2{p[0], p[1], p[2]};
            });
    perBody(require(value, "holding", path), child(path, "holding"), true,
            [&](int arm, const json& held, const std::string& at) {
              frame.holding[arm] = parseHeld(held, at);
            });
    return frame;
  }

  std::optional<HeldGrasp> parseHeld(const json& value, const std::string& path) const {
    if (value.is_null()) return std::nullopt;
    expectObject(value, path, "null or {\"object\": name, \"grasp\": index}");
    expectKeys(value, path, "a holding entry", {"object", "grasp"});
    HeldGrasp held;
    held.object = objectName(require(value, "object", path), child(path, "object"));
    const std::string graspPath = child(path, "grasp");
    const json& grasp = require(value, "grasp", path);
    const std::size_t count = scene_.objects[held.object].grasps.size();
    if (!grasp.is_number_integer() || grasp.get<long long>() < 0)
      fail(graspPath, "expected a grasp index (an integer from 0 to " + std::to_string(count - 1) +
                          "), got " + grasp.dump());
    if (grasp.get<unsigned long long>() >= count)
      fail(graspPath, "grasp index " + grasp.dump() + " out of range: object " +
                          inQuotes(scene_.objects[held.object].name) + " has " +
                          std::to_string(count) + " grasp point" + (count == 1 ? "" : "s"));
    held.grasp = grasp.get<int>();
    return held;
  }

  std::string source_;
  const Scene& scene_;
  std::vector<std::string> armNames_;
  std::vector<std::string> objectNames_;
};

// ---------------------------------------------------------------------------------------------
// Writing

class PlanWriter {
 public:
  PlanWriter(const Plan& plan, const Scene& scene) : plan_(plan), scene_(scene) {
    // Every frame names every arm and object: their JSON strings are made once.
    for (const auto& arm : scene_.arms) quotedArms_.push_back(json(arm.name).dump());
    for (const auto& object : scene_.objects) quotedObjects_.push_back(json(object.name).dump());
  }

  std::string write() {
    out_ += "{\n  \"format\": ";
    string(kPlanFormat);
    out_ += ",\n  \"scene\": ";
    string(plan_.scene);
    out_ += ",\n  \"sequence\": [";
    for (std::size_t i = 0; i < plan_.sequence.size(); ++i) {
      if (i) out_ += ", ";
      string(objectName(plan_.sequence[i], "sequence"));
    }
    out_ += "],\n  \"makespan\": ";
    number(plan_.makespan, "makespan");
    out_ += ",\n  \"max_step\": ";
    number(plan_.maxStep, "max_step");
    if (plan_.maxJointSpeed > 0.0 || !std::isfinite(plan_.maxJointSpeed)) {
      out_ += ",\n  \"max_joint_speed\": ";
      number(plan_.maxJointSpeed, "max_joint_speed");
    }
    out_ += ",\n  \"events\": [";
    for (std::size_t i = 0; i < plan_.events.size(); ++i) {
      out_ += i ? ",\n    " : "\n    ";
      event(plan_.events[i]);
    }
    out_ += plan_.events.empty() ? "],\n" : "\n  ],\n";
    out_ += "  \"frames\": [";
    for (std::size_t i = 0; i < plan_.frames.size(); ++i) {
      out_ += i ? ",\n    " : "\n    ";
      frame(plan_.frames[i], i);
    }
    out_ += plan_.frames.empty() ? "],\n" : "\n  ],\n";
    out_ += "  \"stats\": ";
    out_ += plan_.stats.is_object() ? plan_.stats.dump() : "{}";
    out_ += "\n}\n";
    return std::move(out_);
  }

 private:
  [[noreturn]] static void invalid(const std::string& what) {
    throw std::invalid_argument("planToJson: " + what);
  }

  void string(const std::string& text) { out_ += json(text).dump(); }

  /// The shortest text that reads back as the same double, with ".0" on whole numbers as
  /// nlohmann's dump writes them. Written in place: a plan has tens of thousands of numbers.
  void number(double value, const std::string& what, const char* suffix = "") {
    if (!std::isfinite(value)) invalid(what + suffix + " is not finite");
    std::array<char, 32> text;
    const auto written = std::to_chars(text.data(), text.data() + text.size(), value);
    const std::string_view digits(text.data(), static_cast<std::size_t>(written.ptr - text.data()));
    out_ += digits;
    if (digits.find_first_of(".e") == std::string_view::npos) out_ += ".0";
  }

  const std::string& armName(int arm, const std::string& what) const {
    if (arm < 0 || arm >= static_cast<int>(scene_.arms.size()))
      invalid(what + ": arm index " + std::to_string(arm) + " out of range");
    return scene_.arms[arm].name;
  }

  const std::string& objectName(int object, const std::string& what) const {
    if (object < 0 || object >= static_cast<int>(scene_.objects.size()))
      invalid(what + ": object index " + std::to_string(object) + " out of range");
    return scene_.objects[object].name;
  }

  void arms(const std::vector<int>& list, const std::string& what) {
    out_ += "[";
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i) out_ += ", ";
      string(armName(list[i], what));
    }
    out_ += "]";
  }

  void event(const PlanEvent& e) {
    out_ += "{\"t\": ";
    number(e.t, "event time");
    out_ += ", \"type\": ";
    string(toString(e.type));
    out_ += ", \"object\": ";
    string(objectName(e.object, "event"));
    out_ += ", \"from\": ";
    arms(e.fromArms, "event");
    out_ += ", \"to\": ";
    arms(e.toArms, "event");
    out_ += "}";
  }

  void triple(double a, double b, double c, const std::string& what, const char* suffix) {
    out_ += "[";
    number(a, what, suffix);
    out_ += ", ";
    number(b, what, suffix);
    out_ += ", ";
    number(c, what, suffix);
    out_ += "]";
  }

  void frame(const PlanFrame& f, std::size_t index) {
    const std::string what = "frames[" + std::to_string(index) + "]";
    if (f.arms.size() != scene_.arms.size() || f.holding.size() != scene_.arms.size() ||
        f.objects.size() != scene_.objects.size())
      invalid(what + " does not have one entry per scene arm and object");
    out_ += "{\"t\": ";
    number(f.t, what, ".t");
    out_ += ", \"arms\": {";
    for (std::size_t a = 0; a < f.arms.size(); ++a) {
      if (a) out_ += ", ";
      out_ += quotedArms_[a];
      out_ += ": ";
      triple(f.arms[a][0], f.arms[a][1], f.arms[a][2], what, ".arms");
    }
    out_ += "}, \"objects\": {";
    for (std::size_t o = 0; o < f.objects.size(); ++o) {
      if (o) out_ += ", ";
      out_ += quotedObjects_[o];
      out_ += ": ";
      triple(f.objects[o].x, f.objects[o].y, f.objects[o].theta, what, ".objects");
    }
    out_ += "}, \"holding\": {";
    for (std::size_t a = 0; a < f.holding.size(); ++a) {
      if (a) out_ += ", ";
      out_ += quotedArms_[a];
      out_ += ": ";
      const auto& held = f.holding[a];
      if (!held) {
        out_ += "null";
        continue;
      }
      if (held->object < 0 || held->object >= static_cast<int>(scene_.objects.size()))
        objectName(held->object, what + ".holding");  // throws, naming the index
      if (held->grasp < 0 ||
          held->grasp >= static_cast<int>(scene_.objects[held->object].grasps.size()))
        invalid(what + ".holding: grasp index " + std::to_string(held->grasp) + " out of range");
      out_ += "{\"object\": ";
      out_ += quotedObjects_[static_cast<std::size_t>(held->object)];
      out_ += ", \"grasp\": " + std::to_string(held->grasp) + "}";
    }
    out_ += "}}";
  }

  const Plan& plan_;
  const Scene& scene_;
  std::vector<std::string> quotedArms_, quotedObjects_;
  std::string out_;
};

}  // namespace

Plan parsePlan(const std::string& text, const std::string& sourceName, const Scene& scene) {
  return PlanParser(sourceName, scene).parse(text);
}

Plan readPlan(const std::string& path, const Scene& scene) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(path, 0, 0, "no such file");
  if (std::filesystem::is_directory(path, error))
    throw InputError(path, 0, 0, "is a directory, not a plan file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, 0, "cannot read the file");
  return parsePlan(text.str(), path, scene);
}

std::string planToJson(const Plan& plan, const Scene& scene) {
  return PlanWriter(plan, scene).write();
}

void writePlan(const Plan& plan, const Scene& scene, const std::string& path) {
  const std::string text = planToJson(plan, scene);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, 0, 0, "cannot create the plan file");
  out << text;
  out.flush();
  if (!out) throw InputError(path, 0, 0, "cannot write the plan file");
}

}  // namespace mamp::sequencing
