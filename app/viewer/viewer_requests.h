// Reading the viewer's JSON requests (docs/viewer.md), apart from the session so that tests and
// the fuzzer (fuzz/viewer_request_fuzzer.cpp) drive them directly. Every problem is an
// InputError naming the request and the member at fault (an HTTP 400).
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "mamp/core/scene.h"
#include "mamp/sequencing/pipeline_config.h"

namespace mamp::viewer {

/// Requests are small: a body above this is refused (HTTP 413) before it is read.
inline constexpr std::size_t kMaxRequestBytes = 1 << 20;
/// Deeper JSON is refused: no request needs more than three levels.
inline constexpr int kMaxRequestNesting = 16;

/// The body as JSON (null when empty). Refuses text that is not UTF-8 (at its line:col), JSON
/// that does not parse (at the byte) and nesting deeper than kMaxRequestNesting.
nlohmann::json parseRequestBody(std::string_view body);

/// `scene` with the goals of a {"goals": {"OBJ_1": [x, y, theta] or null, ...}} request applied,
/// all or nothing (the loader's rules: the object exists, the goal keeps it in the workspace).
Scene sceneWithGoals(const Scene& scene, const nlohmann::json& request);

/// `base` with the choices of a {"object_planner": NAME, "arm_planner": NAME, "parallelize":
/// bool} request (every member optional; null is {}) applied and checked. A planner type other
/// than the configured one starts from its defaults.
sequencing::PipelineConfig configForPlanRequest(const sequencing::PipelineConfig& base,
                                                const nlohmann::json& request);

}  // namespace mamp::viewer
