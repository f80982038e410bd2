// OMPL.app's solution paths (`.path` files beside several of its problems: one `x y theta`
// state per line, as ompl::geometric::PathGeometric::printAsMatrix writes them) replayed in an
// imported scene: the robot is placed at every state and each state that collides or leaves the
// workspace is reported. No clearance is added: the question is whether the scene is the
// problem OMPL.app solved, not whether mamp's planners would keep their margin.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mamp/core/scene.h"

namespace mamp::import {

struct PathState {
  Pose2 pose;
  int line = 0;
};

/// Reads the states. A missing file, a line that is not three finite numbers, or a file without
/// states is an InputError at the file and line.
std::vector<PathState> readOmplAppPath(const std::string& pathFile);

/// What is wrong with one state.
struct StateViolation {
  std::size_t index = 0;  // 0-based
  int line = 0;
  Pose2 pose;
  std::vector<std::string> obstacles;  // those the robot touches or overlaps
  bool outsideWorkspace = false;       // some of the robot lies outside the scene's workspace
  bool outsideVolume = false;          // the reference point lies outside the cfg's volume

  std::string describe() const;  // "state 12 (line 12) at [x, y, theta]: overlaps obstacle_3"
};

struct PathReplay {
  std::size_t states = 0;
  std::vector<StateViolation> violations;
  /// The smallest distance from the robot to an obstacle over the clear states, and where.
  double minClearance = 0.0;
  std::size_t closestState = 0;

  bool clear() const { return violations.empty(); }
  std::string summary() const;  // "114 states, all clear (closest approach 0.52 at state 40)"
};

/// Places the scene's first object (the robot) at every state.
PathReplay replayPath(const Scene& scene, const Aabb2& volume,
                      const std::vector<PathState>& states);

}  // namespace mamp::import
