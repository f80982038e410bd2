// Where the validator checked something: at a frame, between a frame and the next, or once for
// the whole plan. Check points follow each other in time: frame k, between k and k + 1, frame
// k + 1; repeated findings at close check points merge into one violation (violation_log.h).
#pragma once

#include <string>

namespace mamp::sequencing::validation {

struct CheckPoint {
  int frame = -1;        // the frame, or the first frame of the interval; -1: none
  bool between = false;  // between `frame` and `frame + 1`
  bool merges = false;   // findings here merge with the same findings at close check points

  /// A check of the whole plan (its fields, sequence, events): no frame, never merged.
  static CheckPoint wholePlan() { return {}; }
  /// A check made once, about one frame (the first, the last): never merged.
  static CheckPoint once(int frame) { return {frame, false, false}; }
  /// One of the checks every frame gets.
  static CheckPoint atFrame(int frame) { return {frame, false, true}; }
  /// One of the checks every interval between consecutive frames gets.
  static CheckPoint betweenFrames(int frame) { return {frame, true, true}; }

  /// Position in time order: frame k is 2k, the interval after it 2k + 1.
  long order() const { return 2L * frame + (between ? 1 : 0); }
  /// True when this check point lies at most one frame after `last`, so that a finding here
  /// continues the one seen there.
  bool continues(const CheckPoint& last) const { return order() <= last.order() + 2; }

  /// "at frame 12", "between frames 12 and 13".
  std::string text() const {
    return between ? "between frames " + std::to_string(frame) + " and " + std::to_string(frame + 1)
                   : "at frame " + std::to_string(frame);
  }
};

}  // namespace mamp::sequencing::validation
