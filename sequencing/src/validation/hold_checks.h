// The checks of what the arms hold. At each frame: a holding arm's wrist is on its grasp point,
// the object does not turn in the grip, no object has more holders than it takes (but at the
// instant of a handoff, when giver and receiver both hold it) nor two arms on one grasp point.
// Between consecutive frames: an object moves only held, throughout, by as many arms as it takes,
// and every change of what an arm holds comes with an event naming the arm.
#pragma once

#include <optional>
#include <vector>

#include "validation/validation_context.h"

namespace mamp::sequencing::validation {

class HoldChecks {
 public:
  explicit HoldChecks(ValidationContext& context);

  /// Frames in order: the grip of a hold is compared with the grip where the hold began.
  void checkFrame(int k);
  /// Between frames k and k + 1: objects move only when held, by as many arms as they take.
  void checkMotionHeld(int k);
  /// Between frames k and k + 1: every change of what an arm holds has its event.
  void checkHoldChanges(int k);
  /// Holds in the first frame are changes from holding nothing before the plan starts.
  void checkFirstHolds();

 private:
  void checkHoldChange(int arm, const std::optional<HeldGrasp>& before,
                       const std::optional<HeldGrasp>& after, int k, double ta, double tb);
  /// True when a handoff event of `object` at time t names every one of `holders`: the instant
  /// at which giver and receiver both hold it.
  bool handoffHolds(double t, int object, const std::vector<int>& holders) const;
  bool hasEvent(double ta, double tb, int object, int arm, bool lettingGo) const;
  /// The (arm, grasp) pairs holding `object` in frame k, in arm order.
  std::vector<std::pair<int, int>> holdersOf(int k, int object) const;
  bool moved(const Pose2& a, const Pose2& b) const;

  ValidationContext& c_;
  std::vector<double> gripReference_;  // per arm: object angle minus wrist angle at hold start
};

}  // namespace mamp::sequencing::validation
