// Arm planning for one object (paper, section 5). The object's path is re-planned with validity =
// collision-free AND graspable (some grasp is realisable, the other arms at rest). Along the
// discretised path each candidate grasp stays valid over intervals; from the start the planner
// takes the grasp valid longest, and just before it becomes invalid switches to the grasp valid
// longest from there, and so on to the goal. A switch between arms is a handoff, a new assignment
// of a two-arm object's points to the same arms a swap, anything else by the same arms a regrasp:
// all come out of this one mechanism. Transit paths to each grasp are planned in arm space with
// the configured arm planner; carrying motions follow from inverse kinematics along the path.
#pragma once

#include <string>
#include <vector>

#include "mamp/core/planning_spaces.h"
#include "mamp/sequencing/manipulation_path.h"
#include "mamp/sequencing/pipeline_config.h"

namespace mamp::sequencing {

struct TransferOutcome {
  bool success = false;
  std::string failure;         // what went wrong, when !success
  bool failureProved = false;  // the object has no collision-free path at all in this world
  ObjectTransfer transfer;
  double objectPathSeconds = 0.0;
  double graspSelectionSeconds = 0.0;
  double armPathSeconds = 0.0;
  int armQueries = 0;
};

class TransferPlanner {
 public:
  TransferPlanner(SceneGeometryPtr geometry, PipelineConfig config);

  /// Plans the transfer of `object` from its initial pose to its goal among the placements of
  /// `world`, every arm starting and ending at rest.
  TransferOutcome plan(int object, const std::vector<ObjectPlacement>& world) const;

  /// Grasp point index used by `arm` in `grasp`, or -1.
  static int graspPointOf(const Grasp& grasp, int arm);
  /// Position of `arm` among the grasp's holds, or -1.
  static int holdIndex(const Grasp& grasp, int arm);

 private:
  class Builder;

  SceneGeometryPtr geometry_;
  PipelineConfig config_;
  double step_;
};

}  // namespace mamp::sequencing
