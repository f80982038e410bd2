// The arm state space shared by every planner: one arm is a compound of three SO(2) joints (angles
// wrap; no joint limits), with a default projection onto the wrist position for the
// projection-based planners (KPIECE, SBL, ...). Its validity checker: no collision with the other
// arms, held at given configurations.
#pragma once

#include <atomic>
#include <utility>
#include <vector>

#include <ompl/base/StateSpace.h>
#include <ompl/base/StateValidityChecker.h>

#include "mamp/core/ignored_values.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/core/workspace_clearance.h"

namespace mamp {

class ArmStateSpace : public ompl::base::CompoundStateSpace {
 public:
  explicit ArmStateSpace(const Arm& arm);

  void registerProjections() override;
  const Arm& arm() const { return arm_; }

 private:
  Arm arm_;
};

ArmConfig armConfigOf(const ompl::base::State* state);
void setArmConfig(ompl::base::State* state, const ArmConfig& q);

class ArmValidityChecker : public ompl::base::StateValidityChecker,
                           public IgnoredValues,
                           public WorkspaceClearance {
 public:
  /// `arms` holds one configuration per scene arm; all but `arm` stay there.
  ArmValidityChecker(ompl::base::SpaceInformation* si, SceneGeometryPtr geometry, int arm,
                     std::vector<ArmConfig> arms);

  using ompl::base::StateValidityChecker::isValid;  // OMPL's overloads stay visible
  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ArmConfig& q) const;
  /// The wrist joint q3 moves no link: arm-arm validity ignores it.
  std::vector<bool> ignoredValues() const override { return {false, false, true}; }
  /// The smallest separation of this arm's links (grown as isValid grows them) from the other
  /// arms'. Links move as maxLinkDisplacement bounds: (l1 + l2) per radian of q1, l2 of q2.
  double workspaceClearance(const ompl::base::State* state) const override;
  double workspaceClearance(const ArmConfig& q) const;
  std::vector<double> displacementPerValue() const override;
  double clearanceRounding() const override { return clearanceRounding_; }

  int arm() const { return arm_; }
  const std::vector<ArmConfig>& arms() const { return arms_; }
  std::uint64_t checkCount() const { return checks_.load(std::memory_order_relaxed); }

 private:
  SceneGeometryPtr geometry_;
  int arm_;
  std::vector<ArmConfig> arms_;
  /// The arms that stay where they are and can reach this one, with their kinematics: worked
  /// out once, not at every check.
  std::vector<std::pair<int, ArmPose>> standing_;
  mutable std::atomic<std::uint64_t> checks_{0};
  double clearanceRounding_ = 0.0;
};

}  // namespace mamp
