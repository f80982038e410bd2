#include "mamp/core/swept_motion_validator.h"

#include <cmath>

#include <ompl/base/SpaceInformation.h>

namespace mamp {

namespace ob = ompl::base;

SweptMotionValidator::SweptMotionValidator(ob::SpaceInformation* si, double maxStep,
                                           DisplacementBound bound)
    : ob::MotionValidator(si), maxStep_(maxStep), bound_(std::move(bound)) {}

unsigned int SweptMotionValidator::stepCount(const ob::State* s1, const ob::State* s2) const {
  const double steps = std::ceil(bound_(s1, s2) / maxStep_);
  return steps < 1.0 ? 1u : static_cast<unsigned int>(steps);
}

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  return checkSteps(s1, s2, StepOrder::FromStart);
}

bool SweptMotionValidator::checkMotionBisecting(const ob::State* s1, const ob::State* s2) const {
  return checkSteps(s1, s2, StepOrder::Bisecting);
}

bool SweptMotionValidator::checkSteps(const ob::State* s1, const ob::State* s2,
                                      StepOrder order) const {
  // As in OMPL, s1 is assumed valid; s2 is checked first because failures cluster at the end.
  bool valid = si_->isValid(s2);
  const unsigned int n = valid ? stepCount(s1, s2) : 0;
  if (n > 1) {
    ob::State* probe = borrowState();
    auto validAt = [&](unsigned int i) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, probe);
      return si_->isValid(probe);
    };
    if (order == StepOrder::FromStart) {
      for (unsigned int i = 1; i < n && valid; ++i) valid = validAt(i);
    } else {
      // Open intervals (low, high) of step indices, widest first: each index 1..n-1 is the
      // middle of exactly one of them.
      std::vector<std::pair<unsigned int, unsigned int>> intervals;
      intervals.reserve(n);
      intervals.emplace_back(0, n);
      for (std::size_t next = 0; next < intervals.size() && valid; ++next) {
        const auto [low, high] = intervals[next];
        const unsigned int middle = low + (high - low) / 2;
        valid = validAt(middle);
        if (middle - low > 1) intervals.emplace_back(low, middle);
        if (high - middle > 1) intervals.emplace_back(middle, high);
      }
    }
    returnState(probe);
  }
  ++(valid ? valid_ : invalid_);
  return valid;
}

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
  const unsigned int n = stepCount(s1, s2);
  ob::State* probe = borrowState();
  bool valid = true;
  unsigned int i = 1;
  for (; i <= n; ++i) {
    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, probe);
    if (!si_->isValid(probe)) {
      valid = false;
      break;
    }
  }
  if (!valid) {
    lastValid.second = static_cast<double>(i - 1) / n;
    if (lastValid.first)
      si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
    ++invalid_;
  } else {
    ++valid_;
  }
  returnState(probe);
  return valid;
}

SweptMotionValidator::~SweptMotionValidator() {
  for (ob::State* state : spare_) si_->freeState(state);
}

ob::State* SweptMotionValidator::borrowState() const {
  {
    std::lock_guard<std::mutex> lock(spareMutex_);
    if (!spare_.empty()) {
      ob::State* state = spare_.back();
      spare_.pop_back();
      return state;
    }
  }
  return si_->allocState();
}

void SweptMotionValidator::returnState(ob::State* state) const {
  std::lock_guard<std::mutex> lock(spareMutex_);
  spare_.push_back(state);
}

}  // namespace mamp
