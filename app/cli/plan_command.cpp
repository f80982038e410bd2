// `mamp plan scene.yaml`: the whole manipulation planner. Prints the sequence, the events, the
// query counts, the time per stage and the makespan, and writes the plan (mamp-plan/1).
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/output_checks.h"
#include "cli/planning_options.h"
#include "cli/scene_options.h"
#include "mamp/sequencing/pipeline.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"

namespace mamp::cli {

namespace {

using namespace mamp::sequencing;

// Past this many, a failed search's rejections are counted, not listed: a large scene can have
// tens of thousands, and the first ones (deepest steps, the proofs replays point to) say most.
constexpr std::size_t kRejectionsListed = 200;

std::string names(const Scene& scene, const std::vector<int>& arms) {
  std::string text;
  for (int a : arms) text += (text.empty() ? "" : ", ") + scene.arms[a].name;
  return text;
}

class PlanCommand : public Command {
 public:
  std::string name() const override { return "plan"; }
  std::string summary() const override {
    return "Plan the whole manipulation: sequence, arm paths, schedule";
  }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    planning_.addTo(app);
    app.add_option("-o,--output", output_, "Write the plan (JSON, mamp-plan/1)");
    app.add_flag("--no-parallelize", noParallelize_,
                 "Keep the sequential plan (no motion parallelization)");
  }

  int run() override {
    if (!output_.empty()) checkOutputFile(output_, "--output");
    const Scene scene = scene_.load();
    PipelineConfig config = planning_.load(scene);
    if (noParallelize_) config.parallelize = false;
    auto geometry = std::make_shared<const SceneGeometry>(
        scene, planners::resolvedClearance(config.planning, scene.workspace));
    ManipulationPipeline pipeline(geometry, config);
    const PipelineResult result = pipeline.run();

    std::cout << std::fixed << std::setprecision(2);
    if (result.outcome == PipelineResult::Outcome::CheckFailed) {
      std::cout << scene_.path << ": the preliminary checks reject the goals:\n";
      for (const auto& f : result.checks.failures())
        std::cout << "  " << f.subject << ": " << f.check << " -- " << f.detail << "\n";
      return kCheckFailed;
    }
    printCounts(result);
    if (result.outcome == PipelineResult::Outcome::NoPlanExists ||
        result.outcome == PipelineResult::Outcome::NoPlanFound) {
      const bool exists = result.outcome == PipelineResult::Outcome::NoPlanExists;
      if (exists)
        std::cout << "no plan exists: every manipulation sequence fails at a step proved "
                     "infeasible\n";
      else if (result.searchStopped)
        std::cout << "no plan found: the search stopped at its time limit (search_time_limit) "
                     "with "
                  << result.sequencing.sequencesConsidered
                  << " sequences decided, none valid (a plan may exist)\n";
      else
        std::cout << "no plan found: every manipulation sequence fails, but not every failure "
                     "is proved (a plan may exist)\n";
      // A replay names earlier rejections by their number, so the list is numbered.
      for (std::size_t k = 0; k < result.rejections.size(); ++k) {
        const auto& r = result.rejections[k];
        if (k == kRejectionsListed) {
          std::cout << "  ... and " << result.rejections.size() - k << " more rejections\n";
          break;
        }
        std::cout << "  " << k + 1 << ". " << (r.proved ? "[proved]    " : "[not found] ")
                  << r.sequences << (r.sequences == 1 ? " sequence " : " sequences ");
        if (!r.suffix.empty()) {
          std::cout << "ending ";
          for (std::size_t i = 0; i < r.suffix.size(); ++i)
            std::cout << (i ? ", " : "") << scene.objects[r.suffix[i]].name;
          std::cout << " ";
        }
        // A replay's proof may mix stages: its line names none.
        std::cout << (r.isReplay() ? "fail: " : "fail at " + std::string(toString(r.stage)) + ": ")
                  << pipeline.describeRejected(r) << ": " << r.reason << "\n";
      }
      return exists ? kNoPlan : kNoPlanFound;
    }

    const Plan& plan = *result.plan;
    std::cout << "sequence    ";
    for (std::size_t i = 0; i < plan.sequence.size(); ++i)
      std::cout << (i ? ", " : "") << scene.objects[plan.sequence[i]].name;
    std::cout << "\nevents\n";
    for (const auto& e : plan.events) {
      std::cout << "  t=" << std::setw(7) << e.t << "  " << std::left << std::setw(8)
                << toString(e.type) << std::right << " " << scene.objects[e.object].name;
      if (!e.fromArms.empty()) std::cout << "  from " << names(scene, e.fromArms);
      if (!e.toArms.empty()) std::cout << "  to " << names(scene, e.toArms);
      std::cout << "\n";
    }
    const auto& t = result.times;
    std::cout << "seconds     checks " << t.preliminaryChecks << ", sequencing " << t.sequencing
              << ", arm planning " << t.armPlanning << ", parallelization " << t.parallelization
              << ", frames " << t.frames << ", validation " << t.validation << ", total " << t.total
              << "\n";
    if (result.parallelization) {
      const auto& p = *result.parallelization;
      std::cout << "parallel    " << p.strategy << " overlap; " << p.mergedReturns
                << " returns to rest dropped, " << p.waits << " arms wait in place, "
                << p.simulations << " schedules simulated; validator: " << p.stepsChecked
                << " steps checked, " << p.stepsDiscarded << " discarded, " << p.candidatesDiscarded
                << " whole candidates discarded\n";
      if (!p.firstDiscarded.empty())
        std::cout << "  first discarded step: " << p.firstDiscarded << "\n";
      for (const auto& c : p.candidates)
        if (c.validated && !c.valid)
          std::cout << "  discarded " << c.strategy << " (" << c.makespan
                    << " s): " << c.firstViolation << "\n";
      for (const auto& o : p.overlaps)
        std::cout << "  overlap   " << o.second << " starts " << o.overlap << " s before "
                  << o.first << " ends (" << o.firstDuration << " s)\n";
    }
    std::cout << "makespan    " << plan.makespan << " s, sequential " << result.sequentialMakespan
              << " s, ratio " << std::setprecision(3) << plan.makespan / result.sequentialMakespan
              << std::setprecision(2) << ", " << plan.frames.size() << " frames\n";

    const ValidationReport& report = result.validation;  // the pipeline validated its plan
    if (!output_.empty() && report.valid()) {            // an invalid plan is never written
      writePlan(plan, scene, output_);
      std::cout << "wrote       " << output_ << "\n";
    }
    if (!report.valid()) {
      std::cout << "the plan FAILS validation (a bug in mamp; please report it), so it is not "
                   "written: "
                << report.summary() << "\n";
      for (std::size_t i = 0; i < std::min<std::size_t>(20, report.violations.size()); ++i)
        std::cout << "  " << formatViolation(report.violations[i]) << "\n";
      return kInvalidPlan;
    }
    return kSuccess;
  }

 private:
  static void printCounts(const PipelineResult& result) {
    const auto& s = result.sequencing;
    std::cout << "queries     " << s.sequencesConsidered
              << (s.sequencesConsidered == 1 ? " sequence" : " sequences") << " considered, "
              << s.objectQueries << " object queries planned, " << s.memoHits << " memo hits, "
              << s.armStageAttempts << " arm-stage attempts\n";
  }

  SceneOptions scene_;
  PlanningOptions planning_;
  std::string output_;
  bool noParallelize_ = false;
};

}  // namespace

std::unique_ptr<Command> makePlanCommand() {
  return std::make_unique<PlanCommand>();
}

}  // namespace mamp::cli
