#include "viewer/viewer_session.h"

#include <memory>

#include "mamp/core/input_error.h"
#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/core/scene_writer.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/sequencing/pipeline.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"
#include "viewer/scene_json.h"
#include "viewer/viewer_requests.h"

namespace mamp::viewer {

namespace {

using nlohmann::json;
using namespace mamp::sequencing;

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
            {"planners", planners}}},
          {"busy", planning_}};
}

json ViewerSession::setGoals(const json& request) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (planning_) throw SessionBusy("a plan is being computed; goals can change once it is done");
    scene_ = sceneWithGoals(scene_, request);
    plan_.reset();
  }
  return state();
}

json ViewerSession::plan(const json& request) {
  Scene scene;
  PipelineConfig config;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    config = configForPlanRequest(config_, request);
    if (planning_) throw SessionBusy("a plan is already being computed; ask again once it is done");
    planning_ = true;
    scene = scene_;
  }
  // Whatever happens below, the session takes requests again afterwards.
  struct PlanningDone {
    ViewerSession& session;
    ~PlanningDone() {
      std::lock_guard<std::mutex> lock(session.mutex_);
      session.planning_ = false;
    }
  } done{*this};

  auto geometry = std::make_shared<const SceneGeometry>(
      scene, planners::resolvedClearance(config.planning, scene.workspace));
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
      answer["search_stopped"] = result.searchStopped;
      break;
    case PipelineResult::Outcome::Planned:
      answer["outcome"] = "planned";
      break;
  }
  for (const auto& r : result.rejections) {
    json suffix = json::array();
    for (int o : r.suffix) suffix.push_back(scene.objects[o].name);
    answer["rejections"].push_back({{"sequences", r.sequences},
                                    {"ending", suffix},
                                    {"stage", toString(r.stage)},
                                    {"step", pipeline.describeRejected(r)},
                                    {"reason", r.reason},
                                    {"proved", r.proved},
                                    {"replay", r.isReplay()}});
  }
  if (result.plan) {
    const ValidationReport report = validatePlan(scene, *result.plan);
    json violations = json::array();
    for (const auto& v : report.violations) violations.push_back(formatViolation(v));
    answer["validation"] = {
        {"valid", report.valid()}, {"summary", report.summary()}, {"violations", violations}};
  }
  answer["plan"] = planJson(result.plan, scene);
  std::lock_guard<std::mutex> lock(mutex_);
  plan_ = result.plan;  // goals cannot have changed meanwhile: edits are refused while planning
  return answer;
}

std::string ViewerSession::sceneYaml() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sceneToYaml(scene_, "Written by the mamp viewer from " + scene_.sourceFile);
}

}  // namespace mamp::viewer
