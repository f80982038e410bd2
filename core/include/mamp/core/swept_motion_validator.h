// Motion checking by physical resolution: a motion is sampled so densely that no point of the
// moving body travels more than `maxStep` between two checked states. This makes "collision-
// checking resolution" a length in the workspace, the same for every planner and for the plan
// format's frame density, instead of OMPL's fraction of the state space's extent.
#pragma once

#include <functional>
#include <mutex>
#include <vector>

#include <ompl/base/MotionValidator.h>

namespace mamp {

class SweptMotionValidator : public ompl::base::MotionValidator {
 public:
  /// Upper bound on how far any point of the body moves along the interpolated motion.
  using DisplacementBound =
      std::function<double(const ompl::base::State*, const ompl::base::State*)>;

  SweptMotionValidator(ompl::base::SpaceInformation* si, double maxStep, DisplacementBound bound);
  ~SweptMotionValidator() override;

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /// The answer of checkMotion(s1, s2), from the same states checked in another order: s2, then
  /// the middle, then the quarters, and so on. A long motion blocked somewhere inside (a
  /// planner's direct start-goal connection) is refuted in a few checks instead of a walk.
  bool checkMotionBisecting(const ompl::base::State* s1, const ompl::base::State* s2) const;

  double maxStep() const { return maxStep_; }
  /// Number of sub-steps the motion from s1 to s2 is checked in (>= 1).
  unsigned int stepCount(const ompl::base::State* s1, const ompl::base::State* s2) const;

 private:
  enum class StepOrder { FromStart, Bisecting };
  /// s2, then the states between in `order`: false at the first invalid one.
  bool checkSteps(const ompl::base::State* s1, const ompl::base::State* s2, StepOrder order) const;

  // Scratch states are recycled so that checking a motion allocates no state in steady state; the
  // mutex keeps the validator safe for planners that check motions from several threads.
  ompl::base::State* borrowState() const;
  void returnState(ompl::base::State* state) const;

  double maxStep_;
  DisplacementBound bound_;
  mutable std::mutex spareMutex_;
  mutable std::vector<ompl::base::State*> spare_;
};

}  // namespace mamp
