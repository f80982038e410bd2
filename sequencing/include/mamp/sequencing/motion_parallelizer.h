// Motion parallelization (paper, section 6), walking the manipulation path from its end to its
// beginning:
//  - two consecutive paths of the same arm: the return to rest between them is dropped and the
//    arm goes directly from one grasp position to the next (a new transit path);
//  - beyond the paper, an arm that would return to rest only to leave again later waits where it
//    is, or goes at once to where it will be needed and waits there, when that is collision-free;
//  - two consecutive paths of different arms (tau1 then tau2): a dichotomic search over the
//    discretised tau1 finds the earliest start of tau2 during tau1 at which the moving arms and
//    the objects they carry never collide (arm-arm, carried object vs carried object, and carried
//    objects vs the objects resting where the sequence assumed, placed or not yet moved).
// Beyond the paper, a second strategy (forward) places each path as early as its arms and objects
// allow among the paths already placed.
//
// Order: an arm does one thing at a time (its motions keep their order, and it does not move but
// in a carry while it holds an object), and each object's carries and events keep their order, so
// a handoff ends only when the receiver holds the object.
//
// Validity: each probe is simulated densely with the planner's clearance (fast, FCL). Every
// candidate schedule (backward, forward, forward with arms moved early, only the returns dropped,
// sequential) is then validated whole, shortest first, and the first valid one is the result.
// A candidate that fails is discarded (counted, with its first violation) and made again with
// the validator checking each step the search settles on, on the stretch of the plan the step
// changes (validateFrames); a step it rejects is discarded and counted, and the search goes on to
// later starts, the last being the parent schedule, valid. The sequential schedule, valid by
// construction, is the last resort.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mamp/core/scene_geometry.h"
#include "mamp/sequencing/pipeline_config.h"
#include "mamp/sequencing/plan_validator.h"
#include "mamp/sequencing/schedule.h"

namespace mamp::sequencing {

struct OverlapRecord {
  std::string first;  // e.g. "ARM_1 (OBJ_3)"
  std::string second;
  double firstDuration = 0.0;  // seconds of the first path
  double overlap = 0.0;        // seconds the second now runs alongside the first
};

/// A whole schedule offered as the result, and the validator's verdict on it.
struct CandidateRecord {
  std::string strategy;  // backward | forward | forward, arms moved early | returns dropped |
                         // sequential (", steps checked" when remade)
  double makespan = 0.0;
  bool validated = false;  // validated whole (candidates after the first valid one are not)
  bool valid = false;
  std::string firstViolation;  // when validated and not valid
};

struct ParallelizationReport {
  double sequentialMakespan = 0.0;
  double parallelMakespan = 0.0;
  int mergedReturns = 0;        // returns to rest dropped between consecutive paths of one arm
  int waits = 0;                // arms waiting where they are instead of returning to rest
  int simulations = 0;          // probes simulated (dense collision checks)
  int stepsChecked = 0;         // steps checked by the validator on the stretch they change
  int stepsDiscarded = 0;       // steps the validator rejected
  std::string firstDiscarded;   // the first violation of the first step rejected
  int candidatesDiscarded = 0;  // whole candidate schedules the validator rejected
  std::string strategy;         // the candidate chosen
  std::vector<OverlapRecord> overlaps;
  std::vector<CandidateRecord> candidates;  // in the order validated, then the others

  double ratio() const {
    return sequentialMakespan > 0.0 ? parallelMakespan / sequentialMakespan : 1.0;
  }
};

/// The schedule chosen, its plan and the validator's report on it.
struct ParallelizedPlan {
  Schedule schedule;
  Plan plan;
  ValidationReport validation;
};

class MotionParallelizer {
 public:
  MotionParallelizer(SceneGeometryPtr geometry, PipelineConfig config);

  /// The shortest valid plan made from a sequential schedule (as Schedule::appendSequentially
  /// builds), or the sequential plan itself when no faster one validates. `sequence` is the
  /// plan's manipulation sequence.
  ParallelizedPlan parallelize(Schedule schedule, const std::vector<int>& sequence,
                               ParallelizationReport& report) const;

  /// True when nothing collides while the schedule runs from `from` to `to` (arms with arms,
  /// moving objects with objects), sampled so densely that nothing moves more than the collision
  /// step between checked states.
  bool collisionFree(const Schedule& schedule, double from, double to) const;

  /// Replaces the dense simulation that judges each probe (collisionFree). For tests: with a
  /// check that accepts everything, the validator alone must keep the plans valid. The check may
  /// be called from several threads at once (parallelizer_threads).
  using ProbeCheck = std::function<bool(const Schedule&, double from, double to)>;
  void setProbeCheck(ProbeCheck check) { probeCheck_ = std::move(check); }

  /// True when no arm does two things at once (its motions keep their order, and it moves only in
  /// a carry while it holds an object) and every object's carries and events keep their order.
  static bool respectsOrder(const Schedule& schedule);

 private:
  /// Threads that make the first round of candidates (parallelizer_threads; 0: the machine's).
  std::size_t parallelThreads() const;

  struct Task {
    std::size_t begin, end;  // motion indices [begin, end)
    std::vector<int> arms;
  };

  void dropReturnsToRest(Schedule& schedule, bool goEarly, bool checkSteps,
                         ParallelizationReport& report) const;
  /// The arm's transit from `from` to `to` with the other arms at `others` (the configured arm
  /// planner), or nothing when none is found.
  std::optional<Motion> directTransit(int arm, const ArmConfig& from, const ArmConfig& to,
                                      std::vector<ArmConfig> others) const;
  /// The paper's walk from the end: each path starts as early as possible during the one
  /// before it, the rest of the plan moving with it.
  void overlapBackward(Schedule& schedule, bool checkSteps, ParallelizationReport& report) const;
  /// Beyond the paper, from the beginning: each path starts as early as its arms and objects
  /// allow (not before the path before it starts) among the paths already placed.
  void overlapForward(Schedule& schedule, bool checkSteps, ParallelizationReport& report) const;
  /// The validator's checks on the frames of [from, to] of a candidate step; a rejection is
  /// counted in the report.
  bool stretchValid(const Schedule& candidate, double from, double to,
                    ParallelizationReport& report) const;
  std::vector<Task> tasks(const Schedule& schedule) const;
  std::string describe(const Schedule& schedule, const Task& task) const;

  bool probeClear(const Schedule& schedule, double from, double to) const {
    return probeCheck_ ? probeCheck_(schedule, from, to) : collisionFree(schedule, from, to);
  }

  SceneGeometryPtr geometry_;
  PipelineConfig config_;
  double step_;
  double maxStep_;
  ProbeCheck probeCheck_;
};

}  // namespace mamp::sequencing
