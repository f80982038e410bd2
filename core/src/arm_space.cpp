#include "mamp/core/arm_space.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "mamp/core/arm_kinematics.h"

namespace mamp {

namespace ob = ompl::base;

namespace {

/// Projects a configuration onto the wrist position: nearby wrists mean nearby arms, which is the
/// coverage the projection planners need.
class WristProjection : public ob::ProjectionEvaluator {
 public:
  WristProjection(const ob::StateSpace* space, const Arm& arm)
      : ob::ProjectionEvaluator(space), arm_(arm) {}

  unsigned int getDimension() const override { return 2; }

  void defaultCellSizes() override {
    const double reach = arm_.link1 + arm_.link2;
    cellSizes_.assign(2, reach / 10.0);
    bounds_.resize(2);
    bounds_.setLow(0, arm_.base.x() - reach);
    bounds_.setHigh(0, arm_.base.x() + reach);
    bounds_.setLow(1, arm_.base.y() - reach);
    bounds_.setHigh(1, arm_.base.y() + reach);
  }

  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const Vec2 wrist = forwardKinematics(arm_, armConfigOf(state)).wrist;
    projection(0) = wrist.x();
    projection(1) = wrist.y();
  }

 private:
  Arm arm_;
};

}  // namespace

ArmStateSpace::ArmStateSpace(const Arm& arm) : arm_(arm) {
  setName("Arm_" + arm.name + getName());
  for (int j = 0; j < 3; ++j) addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  lock();
}

void ArmStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<WristProjection>(this, arm_));
}

ArmConfig armConfigOf(const ob::State* state) {
  const auto* compound = state->as<ob::CompoundState>();
  ArmConfig q;
  for (unsigned j = 0; j < 3; ++j) q[j] = compound->as<ob::SO2StateSpace::StateType>(j)->value;
  return q;
}

void setArmConfig(ob::State* state, const ArmConfig& q) {
  auto* compound = state->as<ob::CompoundState>();
  for (unsigned j = 0; j < 3; ++j)
    compound->as<ob::SO2StateSpace::StateType>(j)->value = wrapAngle(q[j]);
}

ArmValidityChecker::ArmValidityChecker(ob::SpaceInformation* si, SceneGeometryPtr geometry, int arm,
                                       std::vector<ArmConfig> arms)
    : ob::StateValidityChecker(si),
      geometry_(std::move(geometry)),
      arm_(arm),
      arms_(std::move(arms)) {
  for (std::size_t b = 0; b < arms_.size(); ++b) {
    const int other = static_cast<int>(b);
    if (other == arm_ || !geometry_->armsMayMeet(arm_, other)) continue;
    standing_.emplace_back(other, forwardKinematics(geometry_->scene().arms[b], arms_[b]));
  }
  // Kinematics and segment distances round by a few ulps of the largest coordinate they meet:
  // a base's, plus the reach and width of an arm.
  double largest = 1.0;
  for (const Arm& a : geometry_->scene().arms)
    largest = std::max(largest, std::abs(a.base.x()) + std::abs(a.base.y()) + a.link1 + a.link2 +
                                    a.linkWidth + 2.0 * geometry_->clearance());
  clearanceRounding_ = 64.0 * std::numeric_limits<double>::epsilon() * largest;
}

bool ArmValidityChecker::isValid(const ArmConfig& q) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  // The same test as SceneGeometry::firstArmHit, with this arm's kinematics worked out once.
  if (standing_.empty()) return true;
  const ArmPose pose = forwardKinematics(geometry_->scene().arms[arm_], q);
  for (const auto& [other, standing] : standing_)
    if (geometry_->armsCollide(arm_, pose, other, standing)) return false;
  return true;
}

bool ArmValidityChecker::isValid(const ob::State* state) const {
  return isValid(armConfigOf(state));
}

double ArmValidityChecker::workspaceClearance(const ArmConfig& q) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  double clearance = std::numeric_limits<double>::infinity();
  if (standing_.empty()) return clearance;
  const ArmPose pose = forwardKinematics(geometry_->scene().arms[arm_], q);
  for (const auto& [other, standing] : standing_)
    clearance = std::min(clearance, geometry_->armsSeparation(arm_, pose, other, standing));
  return clearance;
}

double ArmValidityChecker::workspaceClearance(const ob::State* state) const {
  return workspaceClearance(armConfigOf(state));
}

std::vector<double> ArmValidityChecker::displacementPerValue() const {
  const Arm& arm = geometry_->scene().arms[arm_];
  return {arm.link1 + arm.link2, arm.link2,
          0.0};  // as maxLinkDisplacement; the wrist moves no link
}

}  // namespace mamp
