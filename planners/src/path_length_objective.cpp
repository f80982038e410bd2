#include "mamp/planners/path_length_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/samplers/InformedStateSampler.h>

namespace mamp::planners {

namespace ob = ompl::base;

namespace {

/// OMPL's sampler, except that a lower cost bound no path can beat is treated as no bound.
class NoFalseLowerBoundSampler : public ob::InformedSampler {
 public:
  NoFalseLowerBoundSampler(const ob::ProblemDefinitionPtr& problem, unsigned int maxNumberCalls,
                           ob::InformedSamplerPtr inner)
      : ob::InformedSampler(problem, maxNumberCalls), inner_(std::move(inner)) {
    leastCost_ = leastPossibleCost(*problem);
  }

  bool sampleUniform(ob::State* state, const ob::Cost& maxCost) override {
    return inner_->sampleUniform(state, maxCost);
  }
  bool sampleUniform(ob::State* state, const ob::Cost& minCost, const ob::Cost& maxCost) override {
    if (excludesNothing(minCost)) return inner_->sampleUniform(state, maxCost);
    return inner_->sampleUniform(state, minCost, maxCost);
  }
  bool hasInformedMeasure() const override { return inner_->hasInformedMeasure(); }
  double getInformedMeasure(const ob::Cost& currentCost) const override {
    return inner_->getInformedMeasure(currentCost);
  }
  double getInformedMeasure(const ob::Cost& minCost, const ob::Cost& maxCost) const override {
    // The measure of what is sampled: the same rule (BIT*'s just-in-time sample counts use it).
    if (excludesNothing(minCost)) return inner_->getInformedMeasure(maxCost);
    return inner_->getInformedMeasure(minCost, maxCost);
  }
  ob::Cost heuristicSolnCost(const ob::State* state) const override {
    return inner_->heuristicSolnCost(state);
  }

 private:
  bool excludesNothing(const ob::Cost& minCost) const {
    return !opt_->isCostBetterThan(ob::Cost(leastCost_), minCost);
  }

  /// The least heuristic cost from a start to a goal, with a relative margin for rounding: any
  /// lower bound at or below it excludes no state a solution could pass through.
  double leastPossibleCost(const ob::ProblemDefinition& problem) const {
    double least = std::numeric_limits<double>::infinity();
    const auto* goals = dynamic_cast<const ob::GoalSampleableRegion*>(problem.getGoal().get());
    if (!goals || goals->maxSampleCount() == 0) return 0.0;
    const auto& si = problem.getSpaceInformation();
    std::vector<ob::State*> goalStates;
    for (unsigned int i = 0; i < std::min(goals->maxSampleCount(), 100u); ++i) {
      goalStates.push_back(si->allocState());
      goals->sampleGoal(goalStates.back());
    }
    for (unsigned int s = 0; s < problem.getStartStateCount(); ++s)
      for (const ob::State* goal : goalStates)
        least = std::min(least, opt_->motionCostHeuristic(problem.getStartState(s), goal).value());
    for (ob::State* goal : goalStates) si->freeState(goal);
    return std::isfinite(least) ? least * (1.0 + 1e-9) + 1e-12 : 0.0;
  }

  ob::InformedSamplerPtr inner_;
  double leastCost_ = 0.0;
};

}  // namespace

ob::InformedSamplerPtr PathLengthObjective::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& problem, unsigned int maxNumberCalls) const {
  return std::make_shared<NoFalseLowerBoundSampler>(
      problem, maxNumberCalls,
      ob::PathLengthOptimizationObjective::allocInformedStateSampler(problem, maxNumberCalls));
}

}  // namespace mamp::planners
