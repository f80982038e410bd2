// The viewer's state and what it can do, independent of HTTP so that tests drive it directly:
// the scene with the goals the user set, the planner configuration, and the last plan.
// Every answer is JSON (docs/viewer.md). Safe to call from several threads: one plan is computed
// at a time, outside the lock, so that the state stays readable meanwhile.
#pragma once

#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "mamp/core/scene.h"
#include "mamp/sequencing/pipeline_config.h"
#include "mamp/sequencing/plan.h"

namespace mamp::viewer {

/// A request that would change the session while a plan is being computed (HTTP 409).
class SessionBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ViewerSession {
 public:
  ViewerSession(Scene scene, sequencing::PipelineConfig config);

  /// Shows a plan read from a file (it must belong to this scene).
  void loadPlan(const std::string& path);

  /// {"scene": ..., "checks": [...], "plan": mamp-plan/1 or null, "planning": {...},
  ///  "busy": true while a plan is being computed}
  nlohmann::json state() const;

  /// Request {"goals": {"OBJ_1": [x, y, theta] or null, ...}}: sets (or clears) those goals,
  /// drops the plan (it no longer matches), and answers with state(). A malformed request or a
  /// goal outside the workspace is an InputError and changes nothing; while a plan is being
  /// computed, SessionBusy.
  nlohmann::json setGoals(const nlohmann::json& request);

  /// Request {"parallelize": bool} (optional): runs the whole pipeline on the current goals and
  /// answers {"outcome": "planned" | "no_plan" | "check_failed", "summary": {...},
  /// "rejections": [...], "checks": [...], "validation": {...}, "plan": ... or null}. While
  /// another plan is being computed, SessionBusy at once (requests are not queued).
  nlohmann::json plan(const nlohmann::json& request);

  /// The scene with the current goals, as a scene file (docs/scene-format.md).
  std::string sceneYaml() const;

 private:
  nlohmann::json checksJson() const;

  mutable std::mutex mutex_;  // guards everything below
  bool planning_ = false;
  Scene scene_;
  sequencing::PipelineConfig config_;
  std::optional<sequencing::Plan> plan_;
};

}  // namespace mamp::viewer
