// The path-length objective mamp gives anytime planners: OMPL's, with an informed sampler that
// does not exclude what OMPL 1.5's BIT* asks it to exclude by mistake.
//
// Why: at every new batch, BIT* (and ABIT*, built on it) in OMPL 1.5 asks its informed sampler
// for states whose heuristic solution cost is at least the start-goal heuristic cost. On SE(2)
// that cost includes the rotation term, but OMPL's path-length sampler measures a state's cost on
// the R^2 part only. When the goal's orientation differs from the start's, every state in the
// x-y ellipse around the start-goal segment is then refused: BIT* never samples there, and fails
// on any query whose path must pass near that segment (a corridor, a pocket). Later OMPL releases
// start each batch at the identity cost instead. Such a lower bound excludes nothing (no path
// costs less than the heuristic cost), so dropping it is exact.
#pragma once

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace mamp::planners {

class PathLengthObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  using ompl::base::PathLengthOptimizationObjective::PathLengthOptimizationObjective;

  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& problem, unsigned int maxNumberCalls) const override;
};

}  // namespace mamp::planners
