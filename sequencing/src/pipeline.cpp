#include "mamp/sequencing/pipeline.h"

#include <ompl/base/ScopedState.h>

#include "mamp/core/planning_spaces.h"
#include "mamp/core/timing.h"
#include "mamp/planners/path_query.h"

namespace mamp::sequencing {

namespace ob = ompl::base;

ManipulationPipeline::ManipulationPipeline(SceneGeometryPtr geometry, PipelineConfig config)
    : geometry_(std::move(geometry)),
      config_(std::move(config)),
      transferPlanner_(geometry_, config_),
      sequencer_(
          static_cast<int>(geometry_->scene().objects.size()),
          [this](int o, ObjectSet s) { return objectStep(o, s); },
          [this](int o, ObjectSet s) { return armStep(o, s); }) {}

std::vector<ObjectPlacement> ManipulationPipeline::worldFor(int object, ObjectSet atGoal) const {
  const Scene& scene = geometry_->scene();
  std::vector<ObjectPlacement> world;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (i == object) continue;
    const bool placed = atGoal & (ObjectSet{1} << i);
    world.push_back({i, placed ? *scene.objects[i].goal : scene.objects[i].initial});
  }
  return world;
}

namespace {

/// "{OBJ_1, OBJ_3}", in scene order.
std::string namesOf(const Scene& scene, ObjectSet set) {
  std::string text = "{";
  bool first = true;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (!(set & (ObjectSet{1} << i))) continue;
    text += (first ? "" : ", ") + scene.objects[i].name;
    first = false;
  }
  return text + "}";
}

}  // namespace

std::string ManipulationPipeline::describeStep(int object, ObjectSet atGoal) const {
  const Scene& scene = geometry_->scene();
  std::string text = scene.objects[object].name + " with ";
  if (atGoal == 0) return text + "every other object at its initial pose";
  return text + namesOf(scene, atGoal) + " at their goals";
}

std::string ManipulationPipeline::describeRejected(const Rejection& rejection) const {
  if (rejection.isReplay()) return namesOf(geometry_->scene(), rejection.deadSet) + " placed first";
  return describeStep(rejection.object, rejection.atGoal);
}

StepVerdict ManipulationPipeline::objectStep(int object, ObjectSet atGoal) {
  const auto start = Clock::now();
  const Scene& scene = geometry_->scene();
  auto si = makeObjectSpaceInformation(geometry_, object, worldFor(object, atGoal),
                                       {config_.planning.collisionStep});
  ob::ScopedState<> from(si), to(si);
  setPose(from.get(), scene.objects[object].initial);
  setPose(to.get(), *scene.objects[object].goal);
  StepVerdict verdict;
  if (!si->isValid(from.get())) {
    verdict.reason = "its initial pose is blocked";
    verdict.proved = true;
  } else if (!si->isValid(to.get())) {
    verdict.reason = "its goal is blocked";
    verdict.proved = true;
  } else {
    const auto outcome =
        planners::solvePathQuery(si, from.get(), to.get(), config_.planning.objectPlanner,
                                 {config_.planning.timeLimit, false});
    verdict.feasible = outcome.solved;
    verdict.proved = outcome.provedInfeasible;
    if (!verdict.feasible) verdict.reason = "no object path: " + planners::describeOutcome(outcome);
  }
  times_.sequencing += secondsSince(start);
  return verdict;
}

StepVerdict ManipulationPipeline::armStep(int object, ObjectSet atGoal) {
  const auto start = Clock::now();
  TransferOutcome outcome = transferPlanner_.plan(object, worldFor(object, atGoal));
  StepVerdict verdict{outcome.success, outcome.failure, outcome.failureProved};
  transfers_[{object, atGoal}] = std::move(outcome);
  times_.armPlanning += secondsSince(start);
  return verdict;
}

const TransferOutcome* ManipulationPipeline::transferFor(int object, ObjectSet atGoal) const {
  const auto it = transfers_.find({object, atGoal});
  return it == transfers_.end() ? nullptr : &it->second;
}

PipelineResult ManipulationPipeline::run() {
  const auto start = Clock::now();
  PipelineResult result;
  const Scene& scene = geometry_->scene();

  auto t0 = Clock::now();
  result.checks = runPreliminaryChecks(
      *geometry_, planners::resolvedCollisionStep(config_.planning, scene.workspace));
  times_.preliminaryChecks = secondsSince(t0);
  if (!result.checks.passed()) {
    result.outcome = PipelineResult::Outcome::CheckFailed;
    result.times = times_;
    return result;
  }

  if (config_.searchTimeLimit > 0.0) {
    // In seconds as doubles: a huge limit would overflow a clock duration.
    const auto searchStart = Clock::now();
    sequencer_.setStopCondition([searchStart, limit = config_.searchTimeLimit] {
      return secondsSince(searchStart) > limit;
    });
  }
  const auto sequence = sequencer_.run();
  result.sequencing = sequencer_.stats();
  result.rejections = sequencer_.rejections();
  result.searchStopped = sequencer_.stopped();
  if (!sequence) {
    result.outcome = !result.searchStopped && allProved(result.rejections)
                         ? PipelineResult::Outcome::NoPlanExists
                         : PipelineResult::Outcome::NoPlanFound;
    times_.total = secondsSince(start);
    result.times = times_;
    return result;
  }
  result.sequence = *sequence;

  Schedule schedule(scene);
  ObjectSet placed = 0;
  for (int object : *sequence) {
    result.transfers.push_back(transferFor(object, placed)->transfer);
    schedule.appendSequentially(result.transfers.back());
    placed |= ObjectSet{1} << object;
  }
  result.sequentialMakespan = schedule.makespan();

  // Either way the plan is validated before it is returned: every candidate a parallelizer
  // offers, shortest first, until one is valid (the sequential plan, valid by construction, last).
  if (config_.parallelize) {
    t0 = Clock::now();
    ParallelizationReport report;
    ParallelizedPlan chosen =
        MotionParallelizer(geometry_, config_).parallelize(std::move(schedule), *sequence, report);
    result.parallelization = report;
    result.plan = std::move(chosen.plan);
    result.validation = std::move(chosen.validation);
    times_.parallelization = secondsSince(t0);
  } else {
    t0 = Clock::now();
    result.plan = planOf(scene, schedule, *sequence, resolvedMaxStep(config_, scene.workspace),
                         config_.maxJointSpeed);
    times_.frames = secondsSince(t0);
    t0 = Clock::now();
    result.validation = validatePlan(scene, *result.plan);
    times_.validation = secondsSince(t0);
  }
  Plan& plan = *result.plan;
  result.makespan = plan.makespan;

  times_.total = secondsSince(start);
  result.times = times_;
  // Only what the same scene, configuration and seed repeat: wall-clock times stay out of the
  // plan file (they are in result.times), so that repeated runs write byte-identical files.
  const auto& stats = result.sequencing;
  plan.stats = {{"sequences_considered", stats.sequencesConsidered},
                {"object_queries", stats.objectQueries},
                {"memo_hits", stats.memoHits},
                {"arm_stage_attempts", stats.armStageAttempts},
                {"sequential_makespan", result.sequentialMakespan},
                {"makespan_ratio",
                 result.sequentialMakespan > 0 ? result.makespan / result.sequentialMakespan : 1.0},
                {"object_planner", config_.planning.objectPlanner.describe()},
                {"arm_planner", config_.planning.armPlanner.describe()},
                {"seed", config_.planning.seed}};
  if (result.parallelization) {
    const auto& p = *result.parallelization;
    nlohmann::json overlaps = nlohmann::json::array();
    for (const auto& o : p.overlaps)
      overlaps.push_back({{"first", o.first},
                          {"second", o.second},
                          {"first_duration", o.firstDuration},
                          {"overlap", o.overlap}});
    nlohmann::json candidates = nlohmann::json::array();
    for (const auto& c : p.candidates) {
      nlohmann::json record = {{"strategy", c.strategy}, {"makespan", c.makespan}};
      if (c.validated) record["valid"] = c.valid;
      if (!c.firstViolation.empty()) record["first_violation"] = c.firstViolation;
      candidates.push_back(record);
    }
    plan.stats["parallelization"] = {{"strategy", p.strategy},
                                     {"merged_returns", p.mergedReturns},
                                     {"waits", p.waits},
                                     {"simulations", p.simulations},
                                     {"steps_checked", p.stepsChecked},
                                     {"steps_discarded", p.stepsDiscarded},
                                     {"candidates_discarded", p.candidatesDiscarded},
                                     {"candidates", candidates},
                                     {"overlaps", overlaps}};
    if (!p.firstDiscarded.empty())
      plan.stats["parallelization"]["first_step_discarded"] = p.firstDiscarded;
  }
  result.outcome = PipelineResult::Outcome::Planned;
  return result;
}

}  // namespace mamp::sequencing
