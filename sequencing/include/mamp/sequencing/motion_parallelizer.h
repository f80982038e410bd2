// Motion parallelization (paper, section 6), walking the manipulation path from its end to its
// beginning:
//  - two consecutive paths of the same arm: the return to rest between them is dropped and the
//    arm goes directly from one grasp position to the next (a new transit path);
//  - beyond the paper, an arm that would return to rest only to leave again later waits where it
//    is, when that is collision-free;
//  - two consecutive paths of different arms (tau1 then tau2): a dichotomic search over the
//    discretised tau1 finds the earliest start of tau2 during tau1 at which the moving arms and
//    the objects they carry never collide (arm-arm, carried object vs carried object, and carried
//    objects vs the objects resting where the sequence assumed, placed or not yet moved).
// Every candidate is simulated densely (no point moving more than the collision step between
// checked states, with the clearance of SceneGeometry), so the result is collision-free between
// states too, not only at the discretised configurations; the pipeline then validates it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mamp/core/scene_geometry.h"
#include "mamp/sequencing/pipeline_config.h"
#include "mamp/sequencing/schedule.h"

namespace mamp::sequencing {

struct OverlapRecord {
  std::string first;  // e.g. "ARM_1 (OBJ_3)"
  std::string second;
  double firstDuration = 0.0;  // seconds of the first path
  double overlap = 0.0;        // seconds the second now runs alongside the first
};

struct ParallelizationReport {
  double sequentialMakespan = 0.0;
  double parallelMakespan = 0.0;
  int mergedReturns = 0;  // returns to rest dropped between consecutive paths of one arm
  int waits = 0;          // arms waiting where they are instead of returning to rest
  int simulations = 0;    // candidate schedules simulated
  std::string strategy;   // which overlap strategy gave the schedule: backward or forward
  std::vector<OverlapRecord> overlaps;

  double ratio() const {
    return sequentialMakespan > 0.0 ? parallelMakespan / sequentialMakespan : 1.0;
  }
};

class MotionParallelizer {
 public:
  MotionParallelizer(SceneGeometryPtr geometry, PipelineConfig config);

  /// The parallel schedule made from a sequential one (as Schedule::appendSequentially builds).
  Schedule parallelize(Schedule schedule, ParallelizationReport& report) const;

  /// True when nothing collides while the schedule runs from `from` to `to` (arms with arms,
  /// moving objects with objects), sampled so densely that nothing moves more than the collision
  /// step between checked states.
  bool collisionFree(const Schedule& schedule, double from, double to) const;

  /// True when no arm is in two motions at once and every object's carries keep their order.
  static bool respectsOrder(const Schedule& schedule);

 private:
  struct Task {
    std::size_t begin, end;  // motion indices [begin, end)
    std::vector<int> arms;
  };

  void dropReturnsToRest(Schedule& schedule, ParallelizationReport& report) const;
  /// The paper's walk from the end: each path starts as early as possible during the one
  /// before it, the rest of the plan moving with it.
  void overlapBackward(Schedule& schedule, ParallelizationReport& report) const;
  /// Beyond the paper, from the beginning: each path starts as early as its arms and objects
  /// allow (not before the path before it starts) among the paths already placed.
  void overlapForward(Schedule& schedule, ParallelizationReport& report) const;
  std::vector<Task> tasks(const Schedule& schedule) const;
  std::string describe(const Schedule& schedule, const Task& task) const;

  SceneGeometryPtr geometry_;
  PipelineConfig config_;
  double step_;
};

}  // namespace mamp::sequencing
