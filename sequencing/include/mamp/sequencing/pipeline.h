// The manipulation planner as three stages with plain data between them (paper, section 3):
//   preliminary checks -> manipulation sequencing + arm planning (memoised together) -> schedule
//   (sequential, or parallelised) -> plan frames.
// Each stage takes its path planner from the configuration.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mamp/core/preliminary_checks.h"
#include "mamp/sequencing/manipulation_sequencer.h"
#include "mamp/sequencing/motion_parallelizer.h"
#include "mamp/sequencing/pipeline_config.h"
#include "mamp/sequencing/plan.h"
#include "mamp/sequencing/plan_validator.h"
#include "mamp/sequencing/schedule.h"
#include "mamp/sequencing/transfer_planner.h"

namespace mamp::sequencing {

struct StageTimes {
  double preliminaryChecks = 0.0;
  double sequencing = 0.0;       // object-only queries
  double armPlanning = 0.0;      // graspable object paths, grasp choice, transit paths
  double parallelization = 0.0;  // including sampling and validating its candidates
  double frames = 0.0;           // without parallelization: sampling the plan
  double validation = 0.0;       // without parallelization: validating the plan
  double total = 0.0;
};

struct PipelineResult {
  /// NoPlanExists: every sequence failed at a step proved infeasible. NoPlanFound: every sequence
  /// failed, some at a step a planner only did not solve (a timeout, or not found at pf's
  /// resolution), so a plan may still exist; or the search stopped at `search_time_limit`.
  enum class Outcome { Planned, NoPlanExists, NoPlanFound, CheckFailed };

  Outcome outcome = Outcome::NoPlanFound;
  bool searchStopped = false;  // NoPlanFound because search_time_limit ran out
  CheckReport checks;
  std::vector<int> sequence;
  std::vector<ObjectTransfer> transfers;  // in sequence order
  std::optional<Plan> plan;
  ValidationReport validation;  // of `plan`, by validatePlan
  SequencingStats sequencing;
  std::vector<Rejection> rejections;
  StageTimes times;
  double sequentialMakespan = 0.0;
  double makespan = 0.0;
  std::optional<ParallelizationReport> parallelization;  // when the plan was parallelised
};

class ManipulationPipeline {
 public:
  ManipulationPipeline(SceneGeometryPtr geometry, PipelineConfig config);

  PipelineResult run();

  /// The sequencer, for inspecting or classifying sequences after (or instead of) run().
  ManipulationSequencer& sequencer() { return sequencer_; }
  /// The world of the step "object moves with `atGoal` at their goals, the rest at initial".
  std::vector<ObjectPlacement> worldFor(int object, ObjectSet atGoal) const;
  /// The arm stage's result for a step, if it was planned.
  const TransferOutcome* transferFor(int object, ObjectSet atGoal) const;

  /// "OBJ_2 with {OBJ_1, OBJ_3} at their goals".
  std::string describeStep(int object, ObjectSet atGoal) const;
  /// The step a rejection failed at, or for a replay "{OBJ_1, OBJ_3} placed first".
  std::string describeRejected(const Rejection& rejection) const;

 private:
  StepVerdict objectStep(int object, ObjectSet atGoal);
  StepVerdict armStep(int object, ObjectSet atGoal);

  SceneGeometryPtr geometry_;
  PipelineConfig config_;
  TransferPlanner transferPlanner_;
  std::map<std::pair<int, ObjectSet>, TransferOutcome> transfers_;
  StageTimes times_;
  ManipulationSequencer sequencer_;
};

}  // namespace mamp::sequencing
