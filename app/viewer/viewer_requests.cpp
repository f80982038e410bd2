#include "viewer/viewer_requests.h"

#include <algorithm>

#include "mamp/core/goal_edit.h"
#include "mamp/core/input_error.h"
#include "mamp/core/utf8_text.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::viewer {

namespace {

using nlohmann::json;

// Requests carry no file position: errors name the request and the JSON member.
constexpr const char* kRequest = "request";

Pose2 poseFrom(const json& value, const std::string& member) {
  if (!value.is_array() || value.size() != 3)
    throw InputError(kRequest, 0, 0, member + ": expected [x, y, theta] or null");
  double v[3];
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number())
      throw InputError(kRequest, 0, 0, member + "[" + std::to_string(i) + "]: expected a number");
    v[i] = value[i].get<double>();
  }
  return Pose2{v[0], v[1], v[2]};
}

// The 1-based line and column of a byte offset.
std::pair<int, int> placeOf(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  const auto lines =
      std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n');
  const auto lineStart = text.rfind('\n', byte == 0 ? 0 : byte - 1);
  const std::size_t column =
      lineStart == std::string_view::npos || byte == 0 ? byte : byte - lineStart - 1;
  return {static_cast<int>(lines) + 1, static_cast<int>(column) + 1};
}

}  // namespace

json parseRequestBody(std::string_view body) {
  if (body.empty()) return nullptr;
  requireUtf8(body, kRequest);
  bool tooDeep = false;
  const json::parser_callback_t limitDepth = [&tooDeep](int depth, json::parse_event_t event,
                                                        json&) {
    if (depth > kMaxRequestNesting &&
        (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start))
      tooDeep = true;
    return !tooDeep;
  };
  try {
    json parsed = json::parse(body, limitDepth);
    if (tooDeep)
      throw InputError(kRequest, 0, 0,
                       "JSON nested deeper than " + std::to_string(kMaxRequestNesting) +
                           " levels; requests need three at most");
    return parsed;
  } catch (const json::parse_error& e) {
    const auto [line, column] = placeOf(body, e.byte == 0 ? 0 : e.byte - 1);
    throw InputError(kRequest, line, column, "the body is not valid JSON");
  } catch (const json::out_of_range&) {
    throw InputError(kRequest, 0, 0, "the body is not valid JSON: a number is out of range");
  }
}

Scene sceneWithGoals(const Scene& scene, const json& request) {
  if (!request.is_object() || !request.contains("goals") || !request["goals"].is_object())
    throw InputError(kRequest, 0, 0, "expected {\"goals\": {\"OBJECT\": [x, y, theta], ...}}");
  Scene edited = scene;
  for (const auto& [name, value] : request["goals"].items()) {
    const std::string member = "goals." + name;
    const int object = requireObject(edited, name, member);
    setGoal(edited, object,
            value.is_null() ? std::nullopt : std::optional<Pose2>(poseFrom(value, member)), member);
  }
  return edited;
}

sequencing::PipelineConfig configForPlanRequest(const sequencing::PipelineConfig& base,
                                                const json& request) {
  if (!request.is_null() && !request.is_object())
    throw InputError(kRequest, 0, 0, "expected a JSON object");
  sequencing::PipelineConfig config = base;
  for (const auto& [key, value] : request.items()) {
    if (key == "parallelize") {
      if (!value.is_boolean()) throw InputError(kRequest, 0, 0, "parallelize: expected a boolean");
      config.parallelize = value.get<bool>();
    } else if (key == "object_planner" || key == "arm_planner") {
      if (!value.is_string()) throw InputError(kRequest, 0, 0, key + ": expected a planner name");
      auto& spec =
          key == "object_planner" ? config.planning.objectPlanner : config.planning.armPlanner;
      // A new planner type starts from its defaults; the same type keeps the configured ones.
      if (spec.type != value.get<std::string>())
        spec = planners::PlannerSpec(value.get<std::string>(), {kRequest, 0, 0});
      planners::validatePlannerSpec(spec);
    } else {
      throw InputError(
          kRequest, 0, 0,
          "unknown member '" + key + "'; expected parallelize, object_planner or arm_planner");
    }
  }
  return config;
}

}  // namespace mamp::viewer
