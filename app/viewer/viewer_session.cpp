#include "viewer/viewer_session.h"

#include <memory>

#include "mamp/core/goal_edit.h"
#include "mamp/core/input_error.h"
#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/core/scene_writer.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/sequencing/pipeline.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "viewer/scene_json.h"

namespace mamp::viewer {

namespace {

using nlohmann::json;
using namespace mamp::sequencing;

// Requests carry no file position: errors name the request and the JSON member.
constexpr const char* kRequest = "request";

json checksToJson(const CheckReport& report) {
  json results = json::array();
  for (const auto& r : report.results)
    results.push_back(
        {{"subject", r.subject}, {"check", r.check}, {"passed", r.passed}, {"detail", r.detail}});
  return results;
}

json planJson(const std::optional<Plan>& plan, const Scene& scene) {
  return plan ? json::parse(planToJson(*plan, scene)) : json(nullptr);
}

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

json summaryJson(const PipelineResult& result) {
  const auto& s = result.sequencing;
  const auto& t = result.times;
  json summary = {{"sequences_considered", s.sequencesConsidered},
                  {"object_queries", s.objectQueries},
                  {"memo_hits", s.memoHits},
                  {"arm_stage_attempts", s.armStageAttempts},
                  {"seconds",
                   {{"checks", t.preliminaryChecks},
                    {"sequencing", t.sequencing},
                    {"arm_planning", t.armPlanning},
                    {"parallelization", t.parallelization},
                    {"frames", t.frames},
                    {"total", t.total}}}};
  if (result.plan) {
    summary["makespan"] = result.plan->makespan;
    summary["sequential_makespan"] = result.sequentialMakespan;
  }
  return summary;
}

}  // namespace

ViewerSession::ViewerSession(Scene scene, PipelineConfig config)
    : scene_(std::move(scene)), config_(std::move(config)) {}

void ViewerSession::loadPlan(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  plan_ = readPlan(path, scene_);
}

json ViewerSession::checksJson() const {
  auto geometry = std::make_shared<const SceneGeometry>(
      scene_, planners::resolvedClearance(config_.planning, scene_.workspace));
  return checksToJson(runPreliminaryChecks(
      *geometry, planners::resolvedCollisionStep(config_.planning, scene_.workspace)));
}

json ViewerSession::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  json planners = json::array();
  for (const auto& entry : planners::plannerEntries()) planners.push_back(entry.name);
  return {{"scene", sceneToJson(scene_)},
          {"checks", checksJson()},
          {"plan", planJson(plan_, scene_)},
          {"planning",
           {{"object_planner", config_.planning.objectPlanner.type},
            {"arm_planner", config_.planning.armPlanner.type},
            {"parallelize", config_.parallelize},
            {"planners", planners}}}};
}

json ViewerSession::setGoals(const json& request) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!request.is_object() || !request.contains("goals") || !request["goals"].is_object())
      throw InputError(kRequest, 0, 0, "expected {\"goals\": {\"OBJECT\": [x, y, theta], ...}}");
    Scene edited = scene_;  // all or nothing
    for (const auto& [name, value] : request["goals"].items()) {
      const std::string member = "goals." + name;
      const int object = requireObject(edited, name, member);
      setGoal(edited, object,
              value.is_null() ? std::nullopt : std::optional<Pose2>(poseFrom(value, member)),
              member);
    }
    scene_ = std::move(edited);
    plan_.reset();
  }
  return state();
}

json ViewerSession::plan(const json& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!request.is_null() && !request.is_object())
    throw InputError(kRequest, 0, 0, "expected a JSON object");
  PipelineConfig config = config_;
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

  auto geometry = std::make_shared<const SceneGeometry>(
      scene_, planners::resolvedClearance(config.planning, scene_.workspace));
  ManipulationPipeline pipeline(geometry, config);
  const PipelineResult result = pipeline.run();

  json answer = {{"summary", summaryJson(result)},
                 {"checks", checksToJson(result.checks)},
                 {"rejections", json::array()}};
  switch (result.outcome) {
    case PipelineResult::Outcome::CheckFailed:
      answer["outcome"] = "check_failed";
      break;
    case PipelineResult::Outcome::NoPlanExists:
      answer["outcome"] = "no_plan";
      break;
    case PipelineResult::Outcome::NoPlanFound:
      answer["outcome"] = "no_plan_found";
      break;
    case PipelineResult::Outcome::Planned:
      answer["outcome"] = "planned";
      break;
  }
  for (const auto& r : result.rejections) {
    json suffix = json::array();
    for (int o : r.suffix) suffix.push_back(scene_.objects[o].name);
    answer["rejections"].push_back({{"sequences", r.sequences},
                                    {"ending", suffix},
                                    {"stage", toString(r.stage)},
                                    {"step", pipeline.describeStep(r.object, r.atGoal)},
                                    {"reason", r.reason},
                                    {"proved", r.proved}});
  }
  plan_ = result.plan;
  if (plan_) {
    const ValidationReport report = validatePlan(scene_, *plan_);
    json violations = json::array();
    for (const auto& v : report.violations) violations.push_back(formatViolation(v));
    answer["validation"] = {
        {"valid", report.valid()}, {"summary", report.summary()}, {"violations", violations}};
  }
  answer["plan"] = planJson(plan_, scene_);
  return answer;
}

std::string ViewerSession::sceneYaml() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sceneToYaml(scene_, "Written by the mamp viewer from " + scene_.sourceFile);
}

}  // namespace mamp::viewer
